#pragma once
// A toy robot exercising what the Panda does not: non-z and negative axes, prismatic and
// continuous joints, a branch and a fixed tip (URDF text; load it from a TempDir).
namespace armada_test {

extern const char* const kToyUrdf;
extern const char* const kToyEmptySrdf;

}  // namespace armada_test
