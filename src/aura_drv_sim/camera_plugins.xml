<library path="lib/libaura_drv_camera_plugins">
  <class name="aura_drv_sim/MonochromeCamera" type="aura::drv::MonochromeCamera" base_class_type="aura::drv::CameraPlugin">
    <description>The DRV's monochrome CCD camera (Arkin 1987, L1222, L2888): digitized at 512 x 480, averaged to
      256 x 256, a pinhole rendered in software with seeded exposure and pixel noise, and its depth image.</description>
  </class>
</library>
