// Exports the monochrome camera model as a pluginlib plugin (aura_drv_sim/MonochromeCamera).
#include "aura_drv_sim/monochrome_camera.h"

#include <pluginlib/class_list_macros.hpp>

PLUGINLIB_EXPORT_CLASS(aura::drv::MonochromeCamera, aura::drv::CameraPlugin)
