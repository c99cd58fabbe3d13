#include "support/moving_fingers.hpp"

#include "armada/scene/scene_loader.hpp"

namespace armada_test {

std::string write_panda_with_moving_fingers(const TempDir& dir) {
  std::string urdf = read_text("config/robots/panda_vamp/panda_vamp.urdf");
  const char* const kLimit = "<limit effort=\"20\" lower=\"0\" upper=\"0.04\" velocity=\"0.2\"/>";
  urdf = replace_once(urdf,
                      "<joint name=\"panda_finger_joint1\" type=\"fixed\">",
                      std::string("<joint name=\"panda_finger_joint1\" type=\"prismatic\">") +
                          kLimit);
  urdf = replace_once(urdf,
                      "<joint name=\"panda_finger_joint2\" type=\"fixed\">",
                      std::string("<joint name=\"panda_finger_joint2\" type=\"prismatic\">") +
                          kLimit);
  urdf = replace_once(urdf, "xyz=\"0 0.065 0.0584\"", "xyz=\"0 0.025 0.0584\"");
  urdf = replace_once(urdf, "xyz=\"0 -0.065 0.0584\"", "xyz=\"0 -0.025 0.0584\"");
  dir.write("panda_moving_fingers.srdf", read_text("config/robots/panda_vamp/panda_vamp.srdf"));
  return dir.write("panda_moving_fingers.urdf", urdf);
}

armada::Scene panda_two_with_moving_fingers(const TempDir& dir) {
  const auto model = armada::load_robot_model(write_panda_with_moving_fingers(dir),
                                              dir.path() + "/panda_moving_fingers.srdf");
  const armada::Scene two = armada::load_scene("panda_two");
  std::vector<armada::SceneRobot> robots;
  for (const armada::SceneRobot& r : two.robots())
    robots.push_back({r.name, model, r.base, static_cast<int>(robots.size()) * model->dof()});
  return armada::Scene("panda_two_fingers", robots, two.obstacles(), {});
}

}  // namespace armada_test
