#pragma once
// TPG shortcutting of a multi-modal TPG (modal_tpg.hpp): shortcut_tpg's attempts (tpg_shortcut.hpp)
// with modes. An attempt replaces a stretch of one arm's nodes by a straight line at the
// velocity limit; the stretch lies within one mode (no attach or detach strictly inside it) and
// holds only free motions and waits: no phase of the straight moves the task asks for
// (ModalTpg::lines: down onto a part, the lift, down onto the target, the skills, the retreat)
// nor any phase in which the arm may touch a part. Most of what it wins is the way home and out
// again between two steps: an arm that has placed a part goes straight on to its next pick.
//
// A line is accepted only when, carrying what the arm carries there,
// - it is collision-free against the scene (the task's fixed obstacles) and every static
//   interval of a part (object_intervals) that the graph lets co-occur with it;
// - it is free of every phase of the other arms that the graph does not order before or after
//   it, each carrying what it carries in that phase (stretches_collide);
// - the graph stays acyclic and its makespan does not grow.
// Edges into the replaced inner nodes move to the line's end; edges out of them to its end too
// (as shortcut_tpg does), or, when that closes a cycle or lengthens the schedule, to its start
// (the other arm waits only for the line to begin: more of its phases co-occur with the line,
// and are checked). Then off the skills' middles, as the construction moves them (only ever
// earlier on the waiting side or later on the waited-for side: stronger). Every path between
// nodes that remain survives (tpg_internal.hpp, splice), so no pair the invariant covers can
// newly co-occur except with the line, which was checked: the extended invariant holds after
// every accepted shortcut. Mode changes, skills, touches, lines and steps are renumbered with
// the nodes.
#include <atomic>

#include "armada/collision/checker.hpp"
#include "armada/tpg/modal_tpg.hpp"
#include "armada/tpg/tpg_shortcut.hpp"

namespace armada {

// `checker` holds the task's scene without its parts (as build_modal_tpg takes it); it is
// restored on return. options.max_velocity must be the plan's (AssemblyPlan::max_velocity).
TpgShortcutStats shortcut_modal_tpg(CollisionChecker& checker, ModalTpg& tpg,
                                    const TpgShortcutOptions& options,
                                    const std::atomic<bool>* stop = nullptr);

}  // namespace armada
