#pragma once
// The skill composer's document (no widgets): a guarded-motion skill as an ordered list of
// actions (thesis 3.3, 6.2), each "search along one direction of a frame at a speed until a
// force threshold, keeping forces on other directions with impedance controllers, within a
// timeout". It is held as the skill loader's own SkillSpec (backend/skills/skill_spec.h), so
// the XML it writes is WriteSkillSpec's and the loader reads it back unchanged.
//
// Validation is the loader's: the spec is written and parsed again by ParseSkillSpecString,
// exactly what `forcecell skill validate` runs, and its diagnostics (with their fields) are
// the composer's messages; a valid spec is also turned into its state machine
// (GenerateStateMachine), whose refusals are messages too.
//
// Every edit is a SkillEditCommand on the composer's undo stack (before / after documents).
// Edits are not refused for what validation finds (a zero threshold, an unknown frame): the
// composer keeps them and the messages say what is wrong; only edits that cannot apply (an
// index out of range) are refused.
//
// Loading takes a thesis <SkillSpecification> as it is, and a forcecell <skill> when it has
// the same form (a chain of guarded motions, each state's one force threshold leading to the
// next); anything more general (loops, several transitions, position or time conditions,
// grippers, two-arm chains) is refused with the reasons.

#include <optional>
#include <string>
#include <vector>

#include <QObject>
#include <QUndoCommand>
#include <QUndoStack>

#include "app/studio_document.h"
#include "backend/library/skill_record.h"
#include "backend/skills/skill_spec.h"
#include "backend/skills/state_machine.h"

namespace fc {
class SkillLibrary;
}

namespace fc::studio {

// What the composer edits: the skill and the name and description it gets in a library.
struct ComposedSkill {
  std::string name = "composed_skill";
  std::string description;
  SkillSpec spec;
};

// One validation message: the loader's diagnostic and the action it concerns (-1: none).
struct ComposerMessage {
  std::string field;      // "Action[z-search]/Direction/threshold"
  std::string message;    // "threshold must not be zero (...)"
  std::string text;       // "name.xml:17: Action[z-search]/Direction/threshold: ..."
  int action = -1;        // index into spec.actions
};

// The action id a loader field names ("Action[y-search]/..." -> "y-search"; "" otherwise).
std::string ActionIdOfField(const std::string& field);

// Why a forcecell <skill> state machine is not a chain of guarded motions (empty: it is one).
std::vector<std::string> ReasonsNotGuardedMotions(const StateMachine& sm);
// The chain of guarded motions as a SkillSpecification (ReasonsNotGuardedMotions must be
// empty). Frames, tools and impedance parameters are collected from the states.
SkillSpec GuardedMotionsToSpec(const StateMachine& sm);

class SkillComposer : public QObject {
  Q_OBJECT

 public:
  explicit SkillComposer(QObject* parent = nullptr);

  // An empty skill: frame f1 and tool tool1 at identity (a project binds both), no actions.
  void New();
  // A skill file: a <SkillSpecification>, or a <skill> of guarded-motion form. On failure
  // the composer is unchanged and the message says why (the loader's diagnostics, or why the
  // file is too general for the composer). path() is then the file for a thesis file, and ""
  // for a <skill> (saving writes the thesis format, never over the <skill> file).
  EditResult Open(const std::string& path);
  // The same for a file's text; path() is "" afterwards.
  EditResult OpenXml(const std::string& xml, const std::string& file_label);

  const ComposedSkill& skill() const { return doc_; }
  const SkillSpec& spec() const { return doc_.spec; }
  const std::string& path() const { return path_; }   // "" : never saved or opened
  QUndoStack* undo_stack() { return &undo_stack_; }
  bool dirty() const { return !undo_stack_.isClean(); }

  // The thesis XML of the present skill (WriteSkillSpec).
  std::string Xml() const;
  // The loader's diagnostics for Xml() plus what GenerateStateMachine refuses; empty: valid.
  const std::vector<ComposerMessage>& messages() const { return messages_; }
  bool valid() const { return messages_.empty(); }
  // The state machine the executor would run (nullopt while there are messages).
  const std::optional<StateMachine>& machine() const { return machine_; }

  // Writes Xml() to `path` atomically (PATH.tmp, renamed over PATH). Refused while the skill
  // has messages. The composer then lives there (undo stack marked clean).
  EditResult SaveXml(const std::string& path);
  // Adds the skill to `library` as a new version of skill().name (thesis format). Refused
  // while the skill has messages. `version` gets the stored version (the latest one when the
  // content is the same).
  EditResult AddToLibrary(SkillLibrary* library, const DeviceRequirements& requirements,
                          int* version = nullptr);

  // ---- edits (each one undoable) ---------------------------------------------------
  // Any change of the document, as one command named `text`.
  EditResult Edit(const QString& text, ComposedSkill after);
  // A new action at `index` (-1: the end): `a`, or when a.id is empty a search in -z of the
  // first frame at 10 mm/s until F_z >= 5 N with a fresh id.
  EditResult AddAction(ActionSpec a = {}, int index = -1);
  EditResult RemoveAction(int index);
  EditResult MoveAction(int from, int to);
  EditResult SetAction(int index, const ActionSpec& a);
  // Search direction of action `index`: output `dir` at |speed| in its sign `sign` (+1/-1).
  EditResult SetSearch(int index, MotionDir dir, int sign);
  // A force constraint on action `index`: on the first free translational output of its
  // frame (z, then y, then x) with 5 N and the first controller (one, M = 10 kg and
  // D = 200 N s/m, is made when there is none).
  EditResult AddConstraint(int index);
  EditResult RemoveConstraint(int index, int constraint);
  EditResult SetFrame(const SkillFrameSpec& f);          // added when the id is new
  EditResult SetTool(const ToolTransformSpec& t);        // added when the id is new
  EditResult SetController(const ImpedanceParamsSpec& c);  // added when the id is new
  EditResult RemoveFrame(const std::string& id);
  EditResult RemoveTool(const std::string& id);
  EditResult RemoveController(const std::string& id);
  EditResult SetName(const std::string& name);
  EditResult SetDescription(const std::string& description);

  // Used by the commands: replaces the document and validates it again.
  void Apply(const ComposedSkill& doc);
  // An action id not used yet, from `stem` ("z-search", "z-search-2", ...).
  std::string FreshActionId(const std::string& stem) const;

 signals:
  // The document changed (edit, undo, redo, open, new); messages() and machine() are new.
  void changed();

 private:
  void Revalidate();
  void Reset(ComposedSkill doc, std::string path);
  std::string Label() const;   // the file name diagnostics carry

  ComposedSkill doc_;
  std::string path_;
  std::vector<ComposerMessage> messages_;
  std::optional<StateMachine> machine_;
  QUndoStack undo_stack_;
};

// An edit of the composer: the document before and after.
class SkillEditCommand : public QUndoCommand {
 public:
  SkillEditCommand(SkillComposer* composer, const QString& text, ComposedSkill before,
                   ComposedSkill after);
  void undo() override;
  void redo() override;

 private:
  SkillComposer* composer_;
  ComposedSkill before_, after_;
};

}  // namespace fc::studio
