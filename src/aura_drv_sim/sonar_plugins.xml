<library path="lib/libaura_drv_sonar_plugins">
  <class name="aura_drv_sim/PolaroidSonar" type="aura::drv::PolaroidSonar" base_class_type="aura::drv::SonarPlugin">
    <description>Polaroid laboratory-grade ultrasonic transducer of the Denning DRV ring (Arkin 1987, L2826):
      0.9-25.5 ft in 0.1 ft steps, a cone sampled by rays, specular loss beyond the critical angle, seeded noise.</description>
  </class>
</library>
