#pragma once
// Internal: the first <collision> of a URDF that is not a sphere, for the loader (which refuses
// it, naming the link) and the sphere cache (which spherizes such a URDF).
#include <tinyxml2.h>

#include <cstring>

namespace armada::model_internal {

struct NonSphereCollision {
  const tinyxml2::XMLElement* link = nullptr;   // null: every collision is a sphere
  const tinyxml2::XMLElement* shape = nullptr;  // its geometry's shape; null when it has none
};

inline NonSphereCollision first_non_sphere_collision(const tinyxml2::XMLElement& robot) {
  for (const auto* link = robot.FirstChildElement("link"); link;
       link = link->NextSiblingElement("link"))
    for (const auto* c = link->FirstChildElement("collision"); c;
         c = c->NextSiblingElement("collision")) {
      const auto* g = c->FirstChildElement("geometry");
      const auto* shape = g ? g->FirstChildElement() : nullptr;
      if (!shape || std::strcmp(shape->Name(), "sphere") != 0) return {link, shape};
    }
  return {};
}

}  // namespace armada::model_internal
