// Exports the Polaroid transducer model as a pluginlib plugin (aura_drv_sim/PolaroidSonar).
#include "aura_drv_sim/polaroid_sonar.h"

#include <pluginlib/class_list_macros.hpp>

PLUGINLIB_EXPORT_CLASS(aura::drv::PolaroidSonar, aura::drv::SonarPlugin)
