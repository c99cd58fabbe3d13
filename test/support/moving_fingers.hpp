#pragma once
// VAMP's Panda with its fingers made to move, as Franka's own URDF has them: panda_finger_joint1
// prismatic (0 to 4 cm), panda_finger_joint2 following it through <mimic>. At 4 cm the fingers
// stand where the shipped model fixes them. The robot then has 8 degrees of freedom, not 9.
#include <string>

#include "armada/scene/scene.hpp"
#include "support/temp_files.hpp"

namespace armada_test {

// Writes panda_moving_fingers.urdf (and .srdf, the shipped one) into `dir`; returns the URDF.
std::string write_panda_with_moving_fingers(const TempDir& dir);

// panda_two (its bases and table) with both arms this model: 16 degrees of freedom.
armada::Scene panda_two_with_moving_fingers(const TempDir& dir);

}  // namespace armada_test
