#pragma once
// A toy robot exercising what the Panda does not: non-z and negative axes, prismatic and
// continuous joints, a branch and a fixed tip, and mimic joints: a prismatic finger following
// the slide, a revolute twin following e_side whose master comes later in the tree, and a joint
// following the twin (a chain). URDF text; load it from a TempDir.
namespace armada_test {

extern const char* const kToyUrdf;
extern const char* const kToyEmptySrdf;

}  // namespace armada_test
