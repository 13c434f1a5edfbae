#pragma once
// The plan as structured output: JSON schemas a server can hold the model to (OpenAI
// json_schema, an Anthropic tool, llama.cpp's json_schema), and the conversions
// between them and the plan. An Action Sequence in JSON becomes the paper's text and
// goes through the same tolerant parser as a text reply, so its errors are located the
// same way; a task in JSON (--flags derive) becomes a planner::Task for planner/sync.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "planner/sequence/action_sequence.hpp"
#include "planner/sync/task.hpp"

namespace tandem::planner::llm {

/// {"steps": [{"skill", "arguments": [...], "depends_on", "on_start": ["F=v"],
/// "on_done": [...], "why"}], "flags": [{"name", "description"}]}; strict (every
/// property required, no others), as OpenAI's strict mode demands.
[[nodiscard]] nlohmann::json sequence_schema();
/// {"steps": [{"kind", "machine", "place", "count"}]}.
[[nodiscard]] nlohmann::json task_schema();

[[nodiscard]] nlohmann::json sequence_to_json(const ActionSequence& sequence);
[[nodiscard]] nlohmann::json task_to_json(const Task& task);

/// What a conversion gives: the value, or an error that names the JSON path.
template <typename T>
struct Converted {
  std::optional<T> value;
  std::string error;
};

/// A JSON reply (text) in sequence_schema() as the paper's text format.
[[nodiscard]] Converted<std::string> sequence_text_from_json(const std::string& reply);
/// A JSON reply (text) in task_schema() as a task.
[[nodiscard]] Converted<Task> task_from_json(const std::string& reply);

/// One behavior tree of stage 2 as the model wrote it.
struct WrittenTree {
  std::string machine;  ///< as the model named it (empty from a text reply)
  std::string xml;
};

/// {"trees": [{"machine", "xml"}]}: stage 2's reply, one tree per machine.
[[nodiscard]] nlohmann::json trees_schema();
/// A JSON reply in trees_schema() as its trees.
[[nodiscard]] Converted<std::vector<WrittenTree>> trees_from_json(const std::string& reply);
/// Every <root>...</root> document in a text reply (in prose, fences or not), in order.
[[nodiscard]] std::vector<WrittenTree> trees_from_text(const std::string& reply);

/// The JSON object in a reply that may wrap it in prose or a code fence, or nullopt.
[[nodiscard]] std::optional<std::string> json_object_in(const std::string& reply);

}  // namespace tandem::planner::llm
