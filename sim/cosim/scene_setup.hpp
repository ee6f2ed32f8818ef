#pragma once
// What the camera sees and how it is built, from the scenario: the renderer's Scene (floor, walls,
// furniture, objects, lights) and the CameraConfig with the robot's camera mount.
#include "sim/camera/camera_config.hpp"
#include "sim/camera/scene.hpp"
#include "sim/scenario/scenario.hpp"

namespace smartobj::sim::cosim {

camera::Scene scene_from_scenario(const scenario::Scenario& s);
camera::CameraConfig camera_config(const scenario::Scenario& s);

}  // namespace smartobj::sim::cosim
