#include "backend/codegen/skill_spec_export.h"

#include <map>

#include "backend/codegen/format.h"
#include "backend/codegen/skill_text.h"

namespace fc::codegen {
namespace {

bool SamePose(const Isometry3& a, const Isometry3& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff() < 1e-12;
}

// A default of the format: the values GenerateStateMachine leaves in an output.
bool DefaultLimits(const OutputSpec& o) { return o.v_max == 0.0 && o.a_max == 0.0 && !o.learn; }

}  // namespace

SkillSpecExport ToSkillSpec(const StateMachine& sm) {
  SkillSpecExport r;
  auto fail = [&](const std::string& why) {
    r.why_not = why;
    r.spec.reset();
    return r;
  };
  if (sm.two_arm()) return fail("a two-arm skill (kinematic chains on two arms)");
  if (sm.level != ControlLevel::kVelocity) return fail("acceleration-level control");
  if (sm.states.empty()) return fail("no states");
  SkillSpec spec;
  spec.source_file = sm.source_file;
  spec.force_limit = sm.force_limit;
  std::map<std::string, Isometry3> frames, tools;
  std::map<std::pair<double, double>, std::string> controllers;
  for (size_t k = 0; k < sm.states.size(); ++k) {
    const SkillState& st = sm.states[k];
    const std::string where = "state " + st.name + ": ";
    if (!st.grippers.empty()) return fail(where + "a gripper action on entry");
    if (st.tare) return fail(where + "re-tares the sensors");
    if (st.estimate_grasp) return fail(where + "estimates the grasp offset");
    if (st.has_orientation) return fail(where + "an orientation target");
    if (!st.v_W_F1.isZero()) return fail(where + "a moving motion frame (conveyor)");
    ActionSpec a;
    a.id = st.name;
    a.tool = st.tool;
    a.timeout_s = st.timeout_s;
    a.direction.motionframe = st.motionframe;
    int search = -1;
    for (int i = 0; i < 6; ++i) {
      const OutputSpec& o = st.outputs[i];
      switch (o.kind) {
        case OutputSpec::Kind::kHold:
          break;
        case OutputSpec::Kind::kPosition:
          return fail(where + "output " + kOutputNames[i] + " is position-controlled");
        case OutputSpec::Kind::kVelocity:
          if (search >= 0) return fail(where + "more than one velocity-controlled output");
          if (!DefaultLimits(o)) return fail(where + "a learned speed or a velocity limit on " + kOutputNames[i]);
          search = i;
          break;
        case OutputSpec::Kind::kForce: {
          if (o.v_max != 0.0 || o.a_max != 0.0) return fail(where + "a velocity limit on force output " + kOutputNames[i]);
          auto [it, added] = controllers.emplace(std::make_pair(o.M, o.D), std::string());
          if (added) {
            std::string id = std::string(kOutputNames[i]) + "-controller";
            for (int n = 2; true; ++n) {
              bool taken = false;
              for (const auto& [key, name] : controllers) taken |= name == id;
              if (!taken) break;
              id = std::string(kOutputNames[i]) + "-controller-" + std::to_string(n);
            }
            it->second = id;
            spec.controllers.push_back({id, o.M, o.D, 0});
          }
          ConstraintSpec c;
          c.type = "forcecontrolled";
          c.controller_id = it->second;
          c.motionframe = st.motionframe;
          c.motiondir = static_cast<MotionDir>(i);
          c.value = o.value;
          a.constraints.push_back(c);
          break;
        }
      }
    }
    if (search < 0) return fail(where + "no search (velocity-controlled) output");
    if (st.transitions.size() != 1) return fail(where + std::to_string(st.transitions.size()) + " transitions");
    const Transition& t = st.transitions.front();
    const std::string next = k + 1 < sm.states.size() ? sm.states[k + 1].name : "done";
    if (t.target != next) return fail(where + "its transition goes to " + t.target + ", not " + next);
    if (!t.increments.empty()) return fail(where + "increments a counter");
    const Condition& c = t.when;
    if (c.kind != Condition::Kind::kForce) return fail(where + "the transition waits for " + c.Describe() + ", not a force threshold");
    if (c.output != search) return fail(where + "the threshold " + c.Describe() + " is not on the search output " + kOutputNames[search]);
    if (c.threshold == 0.0 || c.greater != (c.threshold > 0))
      return fail(where + "the threshold " + c.Describe() + " is not of the form F >= t > 0 or F <= t < 0");
    a.direction.motiondir = static_cast<MotionDir>(search);
    a.direction.search_velocity = st.outputs[search].value;
    a.direction.threshold = c.threshold;
    const auto [f, f_added] = frames.emplace(st.motionframe, st.X_RF1);
    if (!f_added && !SamePose(f->second, st.X_RF1))
      return fail(where + "frame " + st.motionframe + " has another pose than in an earlier state");
    if (f_added) spec.frames.push_back({st.motionframe, st.X_RF1, 0});
    const auto [t_it, t_added] = tools.emplace(st.tool, st.X_ET);
    if (!t_added && !SamePose(t_it->second, st.X_ET))
      return fail(where + "tool " + st.tool + " has another pose than in an earlier state");
    if (t_added) spec.tools.push_back({st.tool, st.X_ET, 0});
    spec.actions.push_back(a);
  }
  if (sm.debounce_samples != 2 || sm.arm_delay_s != 0.04)
    return fail("non-default force debouncing");
  r.spec = spec;
  return r;
}

}  // namespace fc::codegen
