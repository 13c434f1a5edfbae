#include "planner/verify/work_summary.hpp"

#include <algorithm>
#include <set>

namespace tandem::planner {
namespace {

// A count as the model knows it: at the cap it means "at least".
std::string counted(int n, int cap) {
  return (cap > 0 && n >= cap ? "at least " : "") + std::to_string(n);
}

std::string loads(int n, int cap) { return counted(n, cap) + (n == 1 ? " load" : " loads"); }

std::string times(int n, int cap) { return n == 1 ? "once" : counted(n, cap) + " times"; }

int count(const std::map<std::string, int>& m, const std::string& key) {
  const auto it = m.find(key);
  return it == m.end() ? 0 : it->second;
}

// One sentence per name whose count differs: `say(name, amount)` with the actual
// amount, then the expected one; `amount(n)` words a count.
template <typename Amount, typename Say>
void differences(const std::map<std::string, int>& expected,
                 const std::map<std::string, int>& actual, const Amount& amount, const Say& say,
                 std::vector<std::string>& out) {
  std::set<std::string> names;
  for (const auto* m : {&expected, &actual}) {
    for (const auto& [k, v] : *m) names.insert(k);
  }
  for (const std::string& name : names) {
    const int e = count(expected, name), a = count(actual, name);
    if (e != a) out.push_back(say(name, amount(a)) + " (expected " + amount(e) + ")");
  }
}

}  // namespace

std::vector<std::string> WorkSummary::lines() const {
  std::vector<std::string> out;
  for (const auto& [place, n] : dug) out.push_back(loads(n, cap) + " dug at " + place);
  for (const auto& [place, n] : soil) out.push_back(loads(n, cap) + " to " + place);
  for (const auto& [truck, n] : loaded) out.push_back(truck + " loaded with " + loads(n, cap));
  for (const auto& [truck, n] : dumps) out.push_back(truck + " dumps " + times(n, cap));
  for (const auto& [truck, n] : beds) out.push_back(truck + " holds " + loads(n, cap));
  for (const auto& [machine, place] : places) out.push_back(machine + " ends at " + place);
  return out;
}

std::string WorkSummary::text() const {
  std::string out;
  for (const std::string& l : lines()) out += (out.empty() ? "" : "; ") + l;
  return out.empty() ? "nothing" : out;
}

std::vector<std::string> work_differences(const WorkSummary& expected, const WorkSummary& actual) {
  std::vector<std::string> out;
  const int cap = std::max(expected.cap, actual.cap);
  const auto in_loads = [cap](int n) { return loads(n, cap); };
  const auto in_times = [cap](int n) { return times(n, cap); };
  using S = const std::string&;
  differences(
      expected.dug, actual.dug, in_loads, [](S place, S n) { return n + " dug at " + place; }, out);
  differences(
      expected.soil, actual.soil, in_loads, [](S place, S n) { return n + " to " + place; }, out);
  differences(
      expected.loaded, actual.loaded, in_loads,
      [](S truck, S n) { return truck + " loaded with " + n; }, out);
  differences(
      expected.dumps, actual.dumps, in_times, [](S truck, S n) { return truck + " dumps " + n; },
      out);
  differences(
      expected.beds, actual.beds, in_loads,
      [](S truck, S n) { return truck + " ends holding " + n; }, out);
  for (const auto& [machine, place] : expected.places) {
    const auto it = actual.places.find(machine);
    const std::string at = it == actual.places.end() ? "no place" : it->second;
    if (at != place) out.push_back(machine + " ends at " + at + " (expected " + place + ")");
  }
  return out;
}

}  // namespace tandem::planner
