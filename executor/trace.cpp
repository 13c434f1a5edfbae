#include "executor/trace.hpp"

#include <cstdio>

#include "hal/clock.hpp"

namespace tandem::executor {

void TraceRecorder::on_status_change(const TreeNode& node, NodeStatus previous, NodeStatus next) {
  sink_->push_back({context_.tick_count, context_.tick_time, tree_, node.uid(), node.path(), false,
                    previous, next});
}

void TraceRecorder::on_halted(const TreeNode& node) {
  const double t = context_.clock != nullptr ? context_.clock->now() : 0.0;
  sink_->push_back(
      {context_.tick_count, t, tree_, node.uid(), node.path(), true, node.status(), node.status()});
}

std::string format_trace_line(const TraceEvent& e) {
  if (e.halted) return "HALTED " + std::to_string(e.uid) + " " + std::string(e.path);
  return std::to_string(e.tick) + " " + std::to_string(e.uid) + " " + std::string(e.path) + " " +
         std::string(to_string(e.from)) + " -> " + std::string(to_string(e.to));
}

namespace {

std::string json_string(std::string_view s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      out += buffer;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

}  // namespace

std::string format_trace_json(const TraceEvent& e) {
  char time[32];
  std::snprintf(time, sizeof time, "%.6g", e.time);
  std::string out = std::string("{\"t\":") + time + ",\"tick\":" + std::to_string(e.tick) +
                    ",\"tree\":" + json_string(e.tree) + ",\"uid\":" + std::to_string(e.uid) +
                    ",\"path\":" + json_string(e.path);
  if (e.halted) return out + ",\"event\":\"halted\"}";
  return out + ",\"from\":\"" + std::string(to_string(e.from)) + "\",\"to\":\"" +
         std::string(to_string(e.to)) + "\"}";
}

}  // namespace tandem::executor
