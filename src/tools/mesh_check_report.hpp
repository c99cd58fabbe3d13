#pragma once
// The mesh check's lines, as plan prints them.
#include <cstdio>

#include "armada/baseline/mesh_check.hpp"

namespace armada::cli {

inline void print_mesh_check(const MeshCheckResult& m) {
  if (m.collision_free) {
    std::printf("mesh_check: free, min_clearance_mm %.2f (%s %s - %s) at t %.2f s; %zu states",
                m.min_clearance * 1e3, contact_kind_name(m.nearest.kind), m.nearest.first.c_str(),
                m.nearest.second.c_str(), m.contact_time, m.states);
  } else {
    std::printf("mesh_check: contact %s %s %s at t %.2f s; %zu states",
                contact_kind_name(m.nearest.kind), m.nearest.first.c_str(),
                m.nearest.second.c_str(), m.contact_time, m.states);
  }
  if (m.links_without_mesh) std::printf("; %zu links without a mesh", m.links_without_mesh);
  std::printf("\n");
}

}  // namespace armada::cli
