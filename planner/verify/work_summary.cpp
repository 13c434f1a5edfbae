#include "planner/verify/work_summary.hpp"

#include <algorithm>
#include <set>

namespace tandem::planner {
namespace {

std::string loads(int n, int cap) {
  const std::string count = (cap > 0 && n >= cap ? "at least " : "") + std::to_string(n);
  return count + (n == 1 ? " load" : " loads");
}

std::string times(int n, int cap) {
  const std::string count = (cap > 0 && n >= cap ? "at least " : "") + std::to_string(n);
  return n == 1 ? "once" : count + " times";
}

std::set<std::string> keys_of(const std::map<std::string, int>& a,
                              const std::map<std::string, int>& b) {
  std::set<std::string> out;
  for (const auto& [k, v] : a) out.insert(k);
  for (const auto& [k, v] : b) out.insert(k);
  return out;
}

int count(const std::map<std::string, int>& m, const std::string& key) {
  const auto it = m.find(key);
  return it == m.end() ? 0 : it->second;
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
  for (const std::string& place : keys_of(expected.dug, actual.dug)) {
    const int e = count(expected.dug, place), a = count(actual.dug, place);
    if (e != a)
      out.push_back(loads(a, cap) + " dug at " + place + " (expected " + loads(e, cap) + ")");
  }
  for (const std::string& place : keys_of(expected.soil, actual.soil)) {
    const int e = count(expected.soil, place), a = count(actual.soil, place);
    if (e != a) out.push_back(loads(a, cap) + " to " + place + " (expected " + loads(e, cap) + ")");
  }
  for (const std::string& truck : keys_of(expected.loaded, actual.loaded)) {
    const int e = count(expected.loaded, truck), a = count(actual.loaded, truck);
    if (e != a)
      out.push_back(truck + " loaded with " + loads(a, cap) + " (expected " + loads(e, cap) + ")");
  }
  for (const std::string& truck : keys_of(expected.dumps, actual.dumps)) {
    const int e = count(expected.dumps, truck), a = count(actual.dumps, truck);
    if (e != a)
      out.push_back(truck + " dumps " + times(a, cap) + " (expected " + times(e, cap) + ")");
  }
  for (const std::string& truck : keys_of(expected.beds, actual.beds)) {
    const int e = count(expected.beds, truck), a = count(actual.beds, truck);
    if (e != a)
      out.push_back(truck + " ends holding " + loads(a, cap) + " (expected " + loads(e, cap) + ")");
  }
  for (const auto& [machine, place] : expected.places) {
    const auto it = actual.places.find(machine);
    const std::string at = it == actual.places.end() ? "no place" : it->second;
    if (at != place) out.push_back(machine + " ends at " + at + " (expected " + place + ")");
  }
  return out;
}

}  // namespace tandem::planner
