#pragma once
/// Internal to the kitting methods (src/domain/methods/*.cpp): the typed view of the belief, the
/// command statements, and the step sequences that several families share (a pick, a release,
/// a retreat). Preconditions are in raekit/domain/preconditions.hpp, which tests include.
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "raekit/acting/method.hpp"
#include "raekit/acting/program.hpp"
#include "raekit/domain/belief.hpp"
#include "raekit/domain/methods.hpp"
#include "raekit/domain/preconditions.hpp"
#include "raekit/exec/commands.hpp"
#include "raekit/sim/layout.hpp"

namespace raekit::domain::methods {

namespace L = sim::layout;
namespace cmd = exec::cmd;
using acting::Command;
using acting::Context;
using acting::MethodLibrary;
using acting::MethodTemplate;
using acting::Stmt;
using acting::Step;
using acting::Subtask;
using acting::Task;
using acting::Value;
using acting::Values;
using Options = MethodOptions;

/// An int (an arm, a part id) computed from a method's context.
using IntOf = std::function<int(const Context&)>;
/// A claim key (arm_owner) computed from a method's context.
using OwnerOf = std::function<std::string(const Context&)>;

// ---- the typed view of the method's context ----

/// The belief a condition or step reads.
[[nodiscard]] inline const Belief& belief(const Context& c) { return c.as<Belief>(); }
/// An int task argument or parameter (arms, AGVs, shipments, slots, part ids).
[[nodiscard]] inline int to_int(const Value& v) { return static_cast<int>(v.as_int()); }
/// The (order, shipment, slot) starting at task argument `first`.
[[nodiscard]] SlotRef slot_ref(const Context& c, std::size_t first = 0);
/// The same from a task (in preconditions).
[[nodiscard]] SlotRef task_slot(const Task& t, std::size_t first = 0);
/// The kit of the task's (order, shipment) arguments 0 and 1.
[[nodiscard]] const Kit& task_kit(const Context& c);
[[nodiscard]] Kit& task_kit(Belief& b, const Context& c);
/// Task argument `i` as an int (preconditions and bindings).
[[nodiscard]] inline int int_arg(const Task& t, std::size_t i) { return to_int(t.args.at(i)); }

// ---- notes ----

/// A note on slot `sl` of (order, shipment), in the one format lost_by_cause reads:
/// "<order> shipment <n> <product> (<type>): <what>".
[[nodiscard]] std::string slot_note(const std::string& order, int shipment, const Slot& sl,
                                    const std::string& what);

// ---- commands (built with exec::cmd, never by name) ----

/// A command computed from the context when the step is reached.
[[nodiscard]] Stmt command(std::function<Command(const Context&)> make);
/// A constant command.
[[nodiscard]] Stmt command(Command c);

// ---- arms as resources ----

/// The claim key of the kit of the task's (order, shipment) arguments 0 and 1.
[[nodiscard]] std::string kit_owner(const Context& c);
/// Wait (0.5 s at a time, while there is time) until every arm of `arms_of(c)` is free for
/// `owner_of(c)`, then claim them all in one step: the check and the claim happen in one Progress,
/// so two stacks cannot both take an arm, and a method holds all of its arms or none (no
/// deadlock between a relay waiting for one arm and a direct transfer holding it). Fails when
/// time runs out first.
[[nodiscard]] Stmt claim_arms(std::function<std::vector<int>(const Context&)> arms_of,
                              OwnerOf owner_of, const Options& o);
/// A finally update (MethodTemplate::finally): every arm `owner_of(c)` claims is free again.
[[nodiscard]] acting::Finally release_arms(OwnerOf owner_of);
/// Wait (0.5 s at a time, while there is time) until the other arm works at no spot within
/// o.arm_spacing (in y) of `y_of(c)`, then make it arm `arm_of(c)`'s work spot (ArmBelief::
/// work_y). While it waits it has no spot of its own. Fails when time runs out first or after
/// o.spot_wait_max s of waiting. Two arms at work at once so never pick or place side
/// by side (the platform's clearance checks would refuse or stop them, and two arms next to each
/// other could each block the other's way out).
[[nodiscard]] Stmt claim_spot(IntOf arm_of, std::function<double(const Context&)> y_of,
                              const Options& o);
/// Arm `arm_of(c)` is done at its work spot.
[[nodiscard]] Stmt leave_spot(IntOf arm_of);
/// A finally update for a pick: an arm that ends it without a part (the pick failed) is done at
/// the part's spot, which its claim would otherwise keep from the other arm while this arm
/// tries something else (a belt part's wait, another bin).
[[nodiscard]] acting::Finally leave_spot_unless_gripping(IntOf arm_of);
/// An arm motion that waits and tries again (0.5 s, up to 20 times) when the platform refuses it
/// for the other arm's committed motion ("arm conflict") or stops it for coming too close to the
/// other arm ("arm proximity"): with both arms at work those are passing, not failures of the
/// transfer. A plan refused for a start in collision goes straight up 0.12 m (retreat) and tries
/// once more. Any other failure (or the last try's) fails the method as a command would.
[[nodiscard]] Stmt motion(IntOf arm_of, std::function<Command(const Context&)> make);
/// motion() that does not fail the method: the last try's failure is left in Context::last.
[[nodiscard]] Stmt try_motion(IntOf arm_of, std::function<Command(const Context&)> make);
/// The previous command failed because its goal cannot be reached (no IK solution, or every one
/// in collision).
[[nodiscard]] bool goal_unreachable(const Context& c);

// ---- shared conditions and steps ----

/// suction(arm_of(c), off / on).
[[nodiscard]] Stmt suction_off(IntOf arm_of);
[[nodiscard]] Stmt suction_on(IntOf arm_of);
/// The arm lets go of its part on purpose: releasing (the grip's loss is expected, not a drop),
/// then suction off. What the belief makes of the part after is the caller's.
[[nodiscard]] std::vector<Stmt> release_grip(IntOf arm_of);
/// The type of the part arm `arm` holds ("" when none is believed).
[[nodiscard]] std::string held_type(const Belief& b, int arm);
/// Height of a part's top above its origin.
[[nodiscard]] double top_of(const std::string& type);
/// Where arm `arm` throws parts away when it has to stop first (clear_hands): over the middle
/// of the discard area.
[[nodiscard]] Eigen::Vector3d throw_spot(int arm);
/// The previous command returned result 1.
[[nodiscard]] bool last_true(const Context& c);
/// The order of the task (its first argument) was asked to pause for a higher-priority order.
[[nodiscard]] bool paused(const Context& c);
/// Straight up by lift_at (less near the trays, at the edge of the reach) from where arm
/// `arm_of(c)` is.
[[nodiscard]] Stmt retreat_lift(IntOf arm_of, const Options& o);
/// The other arm's rail away from the work when its base is within 1.1 m (in y) of `y_of(c)`,
/// when that arm is ours to move: already claimed by this kit, or free (claimed for the move).
/// An arm another kit holds is left alone; the platform's conflict checks keep the two apart.
[[nodiscard]] Stmt clear_other_arm(IntOf arm_of, std::function<double(const Context&)> y_of);
/// The steps of a pick from above of believed part `part_of(c)` by `arm_of(c)`: pre-grasp,
/// suction on, approach until contact, check the vacuum, lift. Belt parts: the arm waits at the
/// intercept point until the part is due. A drop while lifting: the dropped-part recovery
/// (`recover`), else the pick fails. A belt part whose intercept lies beyond the arm's reach
/// (or below `belt_min_y(c)` when given) fails it before the arm moves: "belt part passed".
[[nodiscard]] std::vector<Stmt> pick_steps(
    IntOf arm_of, IntOf part_of, bool belt, const Options& o, bool recover = true,
    std::function<double(const Context&)> belt_min_y = {});
/// Release the held part of `arm_of(c)` at `target_of(c)` (the world origin of the part, with
/// its yaw), then retreat. With `throw_if_faulty`, a held part believed faulty once the arm is
/// above the target (a quality sensor saw it under the cup) is thrown away instead
/// (throw_held_steps) and nothing is released at the target. With `retarget`, a target the arm
/// cannot reach above (goal_unreachable) is replaced by what retarget chooses, up to
/// kRetargets times; retarget returns false when there is no other (the method fails).
using Retarget = std::function<bool(Belief&, const Context&)>;
inline constexpr int kRetargets = 3;
[[nodiscard]] std::vector<Stmt> release_steps(IntOf arm_of,
                                              std::function<Pose(const Context&)> target_of,
                                              const Options& o, bool throw_if_faulty = false,
                                              Retarget retarget = {});
/// The held part of `arm_of(c)` put down at a free spot in a bin (stock_spot, chosen with the
/// part in hand), keeping its yaw; fails "no free spot in a bin" when there is none (m_stock,
/// m_put_back).
[[nodiscard]] std::vector<Stmt> stock_held_steps(IntOf arm_of, const Options& o);
/// The held part of `arm_of(c)` carried across the discard area (the throw armed: run.cpp's
/// let-go event switches the suction off over the area while the arm moves; without one, it is
/// released at the transit's end).
[[nodiscard]] std::vector<Stmt> throw_held_steps(IntOf arm_of);
/// clear_hands(the kit's claim key): the arms this kit holds (and free ones), never the other
/// kit's.
[[nodiscard]] Stmt clear_hands_of_kit();
/// The relay's second half: arm `param(putter)` puts its part down at a free hand-off spot in
/// bin 3 or 4 and goes home; arm `param(taker)` picks it up there and places it in the slot of
/// the task's arguments 0-2 (m_relay: the fetching arm puts; m_flip_relay: the helper that
/// turned the part over; m_reclaim: the arm that took it from the other tray).
[[nodiscard]] std::vector<Stmt> relay_through_spot(std::size_t putter, std::size_t taker,
                                                   const Options& o);
/// `a` then `b`.
[[nodiscard]] std::vector<Stmt> cat(std::vector<Stmt> a, const std::vector<Stmt>& b);

}  // namespace raekit::domain::methods
