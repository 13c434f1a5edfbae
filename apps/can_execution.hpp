#pragma once
// `tandem execute --hal can`: one tree per machine on the wall clock against machines
// on CAN (tandem ecu, or real machines' ECUs behind a cannelloni gateway), with the
// sensing flags that arrive on the bus.

#include <optional>
#include <string>
#include <vector>

namespace tandem::apps {

struct CanExecution {
  std::vector<std::string> inputs;  ///< plan directories or tree files
  std::string site;
  std::string bus;  ///< udp://LOCAL[,PEER]
  std::string out;  ///< result.json, when set
  double speed = 1;
  double time_limit_s = 1800;
  double link_wait_s = 10;  ///< wall seconds to wait for every machine's heartbeat
  std::string blackboard;   ///< --blackboard: memory (empty), a SQLite file or postgres://
  /// --only: this machine's tree alone (the others run in other processes, sharing the
  /// blackboard; sensing writes its flags there: tandem ecu --blackboard).
  std::string only;
  /// With `out`: also each tree's run as btlog/<machine>.btlog beside it (Groot2).
  bool btlog = false;
};

/// The exit code: 0 when every tree succeeded, 1 when one failed or a link was lost.
[[nodiscard]] int execute_over_can(const CanExecution& options);

}  // namespace tandem::apps
