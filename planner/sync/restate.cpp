#include "planner/sync/restate.hpp"

namespace tandem::planner {
namespace {

std::string buckets(int n) { return std::to_string(n) + (n == 1 ? " bucket" : " buckets"); }

// Walks the task as the coordinator does, saying and counting each piece of work.
class Restater {
 public:
  explicit Restater(const site::Site& site) : site_(site) {
    for (const site::Machine& m : site.machines) {
      place_[m.id] = m.initial_place;
      if (m.type == site::MachineType::kExcavator && excavator_.empty()) excavator_ = m.id;
    }
  }

  void step(const TaskStep& s) {
    using Kind = TaskStep::Kind;
    switch (s.kind) {
      case Kind::kExcavateTo: {
        const std::string from = dig_place(s.source);
        say(excavator_, buckets(s.count) + " from " + from + " to " + s.place);
        out_.work.dug[from] += s.count;
        out_.work.delivered[s.place] += s.count;
        break;
      }
      case Kind::kLoad:
        load(s.machine, s.count, s.source);
        break;
      case Kind::kTransport: {
        if (bed_[s.machine] == 0) load(s.machine, 1, "");
        const std::string to = s.place.empty() ? dumping_site() : s.place;
        said_[s.machine].back() += ", dumped at " + to;
        dump(s.machine, to);
        break;
      }
      case Kind::kDumpAt: {
        const std::string at = s.place.empty() ? place_[s.machine] : s.place;
        say(s.machine, "dumps " + (s.place.empty() ? "where it stands (" + at + ")" : "at " + at) +
                           (bed_[s.machine] == 0 ? ", with no load the plan put in it" : ""));
        dump(s.machine, at);
        break;
      }
      case Kind::kMove:
        say(s.machine, "drives to " + s.place);
        place_[s.machine] = s.place;
        break;
      case Kind::kInitialPose:
        say(excavator_, "back to its initial pose");
        break;
      case Kind::kLevelBed:
        say(excavator_, "levels the soil on the bed of " + s.machine);
        break;
      case Kind::kLevelPlace:
        say(excavator_, "levels " + s.place);
        break;
      case Kind::kGather:
        say(excavator_, "gathers the soil at " + s.place);
        break;
    }
  }

  Restatement finish(const ActionSequence& sequence) {
    for (const site::Machine& m : site_.machines) out_.work.ends[m.id] = m.initial_place;
    for (const Step& s : sequence.steps) {
      if (s.skill == "move" && s.arguments.size() > 1)
        out_.work.ends[s.machine()] = s.arguments[1].value;
    }
    for (const auto& [truck, n] : bed_) {
      if (n > 0) out_.work.beds[truck] = n;
    }
    for (const std::string& machine : order_) {
      std::string line = machine + ": ";
      if (trips_[machine] > 0)
        line += std::to_string(trips_[machine]) + (trips_[machine] == 1 ? " trip; " : " trips; ");
      for (std::size_t k = 0; k < said_[machine].size(); ++k)
        line += (k ? "; " : "") + said_[machine][k];
      line += "; ends at " + out_.work.ends[machine];
      out_.lines.push_back(line);
    }
    return std::move(out_);
  }

 private:
  void say(const std::string& machine, std::string phrase) {
    if (!said_.count(machine)) order_.push_back(machine);
    said_[machine].push_back(std::move(phrase));
  }

  void load(const std::string& truck, int n, const std::string& source) {
    const std::string from = dig_place(source);
    say(truck, "trip " + std::to_string(++trips_[truck]) + ": " + buckets(n) + " from " + from);
    out_.work.dug[from] += n;
    out_.work.loaded[truck] += n;
    bed_[truck] += n;
    if (const auto loading = first_place_of_kind(site_, site::PlaceKind::kLoadingSite))
      place_[truck] = *loading;
  }

  void dump(const std::string& truck, const std::string& at) {
    ++out_.work.dumps[truck];
    if (bed_[truck] > 0) out_.work.delivered[at] += bed_[truck];
    bed_[truck] = 0;
    place_[truck] = at;
  }

  // Where the excavator digs when a step does not say: as the coordinator decides.
  std::string dig_place(const std::string& source) const {
    const auto at = place_.find(excavator_);
    const std::string place =
        planner::dig_place(site_, at == place_.end() ? "" : at->second, source);
    return place.empty() ? "the mound" : place;
  }
  std::string dumping_site() const {
    return first_place_of_kind(site_, site::PlaceKind::kDumpingSite).value_or("the dumping site");
  }

  const site::Site& site_;
  std::string excavator_;
  std::map<std::string, std::string> place_;
  std::map<std::string, int> bed_;
  std::map<std::string, int> trips_;
  std::map<std::string, std::vector<std::string>> said_;
  std::vector<std::string> order_;
  Restatement out_;
};

}  // namespace

Restatement restate(const Task& task, const ActionSequence& sequence, const site::Site& site) {
  Restater r(site);
  for (const TaskStep& s : task.steps) r.step(s);
  return r.finish(sequence);
}

}  // namespace tandem::planner
