#pragma once
// What flag and machine nodes reach outside their tree: the Global Blackboard, the
// site's records, the machines by model_name, the human gate, and a log of events
// worth a person's attention (refused writes, confirmations, command failures).

#include <iosfwd>
#include <map>
#include <string>
#include <vector>

namespace tandem::hal {
class Machine;
}
namespace tandem::site {
class Site;
}

namespace tandem::executor {

class GlobalBlackboard;

/// Decides WaitForClick gates.
class HumanGate {
 public:
  virtual ~HumanGate() = default;
  /// True to go on, false to fail the node.
  [[nodiscard]] virtual bool confirm(const std::string& button_info,
                                     const std::string& window_title) = 0;
};

/// Confirms every gate at once (rehearsal); each confirmation is logged.
class AutoConfirmGate final : public HumanGate {
 public:
  [[nodiscard]] bool confirm(const std::string&, const std::string&) override { return true; }
};

/// Asks a person: prints the gate to `out`, reads a line from `in`; an empty line, "y"
/// or "yes" goes on, anything else (or the end of input) fails the node.
class TerminalGate final : public HumanGate {
 public:
  TerminalGate(std::istream& in, std::ostream& out) : in_(in), out_(out) {}
  [[nodiscard]] bool confirm(const std::string& button_info,
                             const std::string& window_title) override;

 private:
  std::istream& in_;
  std::ostream& out_;
};

struct ExecutorServices {
  GlobalBlackboard* flags = nullptr;
  const site::Site* site = nullptr;
  std::map<std::string, hal::Machine*> machines;  ///< by ROS2-TMS model_name
  HumanGate* gate = nullptr;
  std::string writer;            ///< who this tree writes flags as (a machine id)
  std::vector<std::string> log;  ///< "<time> <node path>: <event>"
};

}  // namespace tandem::executor
