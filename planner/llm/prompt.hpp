#pragma once
// The prompts, from files (planner/llm/prompts/*.txt, built into the program; a
// directory given at run time overrides any of them) filled from the site: its
// machines, the skill table, its places and their synonyms, its default flags and
// their meaning, its safety rules, and one worked example made from the site's own
// names. Nothing of a particular scenario is in a prompt.

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "planner/sequence/action_sequence.hpp"
#include "site/site.hpp"

namespace tandem::planner::llm {

/// How the plan's flags are made. kLlm: the model writes the flags, as in the paper.
/// kDerive: the model writes only the work in order (a task); planner/sync makes the
/// flags.
enum class FlagMode { kLlm, kDerive };

/// Template name ("site", "sequence", "task", "user", "repair", "reply_text",
/// "reply_json", "reply_task"; stage 2's "trees", "trees_user", "repair_trees",
/// "reply_trees_json", "reply_trees_text") -> text with {{placeholders}}.
using PromptSet = std::map<std::string, std::string>;

[[nodiscard]] PromptSet builtin_prompts();
/// The built-in prompts with every NAME.txt in `dir` in place of its own. Throws
/// std::runtime_error naming a file that cannot be read or a name that is no template.
[[nodiscard]] PromptSet prompts_with_overrides(const std::filesystem::path& dir);

/// `{{name}}` replaced by values[name]. Throws std::runtime_error naming a placeholder
/// that has no value, so a mistyped template fails before any request is sent.
[[nodiscard]] std::string fill(const std::string& text,
                               const std::map<std::string, std::string>& values);

struct Prompts {
  std::string system;
  std::string user;
};

/// The system prompt for the site and mode, and the user prompt of the instruction.
/// `structured`: the reply comes as JSON in the schema (structured_plan.hpp).
[[nodiscard]] Prompts plan_prompts(const PromptSet& set, const site::Site& site,
                                   const std::string& instruction, FlagMode mode, bool structured);

/// The worked example's plan on this site (a truck loaded once and sent to dump, or one
/// bucket dug to the temporary site), as the coordinator writes it; nullopt when the
/// site has neither.
[[nodiscard]] std::optional<ActionSequence> example_plan(const site::Site& site);

/// What stage 2's prompt shows besides the site, from outside this folder: the
/// executor's node catalog and a worked example (a small plan of the site and the trees
/// the deterministic compiler writes for it).
struct TreePromptInputs {
  std::string dialect = "btcpp4";  ///< the dialect the trees are to be written in
  std::string catalog;             ///< one line per node: its name, kind and ports
  std::string example_sequence;
  std::string example_trees;
};

/// Stage 2 (--bt-stage llm): the system prompt for the site, and the user prompt of the
/// Action Sequence to write trees for.
[[nodiscard]] Prompts tree_prompts(const PromptSet& set, const site::Site& site,
                                   const std::string& sequence, const TreePromptInputs& inputs,
                                   bool structured);
/// Stage 2's repair round: what was wrong with the trees, and to write them again.
[[nodiscard]] std::string tree_repair_prompt(const PromptSet& set, const std::string& findings,
                                             bool structured);

/// The repair round's message: what was wrong, and to write the plan again.
[[nodiscard]] std::string repair_prompt(const PromptSet& set, const std::string& findings,
                                        FlagMode mode, bool structured);

}  // namespace tandem::planner::llm
