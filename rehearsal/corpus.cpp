#include "rehearsal/corpus.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "twin/machine_spec.hpp"

namespace tandem::rehearsal {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += (out.empty() ? "" : "; ") + l;
  return out;
}

int count_in(const std::map<std::string, int>& m, const std::string& key) {
  const auto it = m.find(key);
  return it == m.end() ? 0 : it->second;
}

// A stated map against the plan's: every name either has.
void compare(const char* what, const std::optional<std::map<std::string, int>>& expected,
             const std::map<std::string, int>& actual, std::vector<std::string>& out) {
  if (!expected) return;
  std::map<std::string, int> names = *expected;
  for (const auto& [k, v] : actual) names.emplace(k, 0);
  for (const auto& [name, unused] : names) {
    const int e = count_in(*expected, name), a = count_in(actual, name);
    if (e != a)
      out.push_back(std::string(what) + " " + name + ": " + std::to_string(a) + " (expected " +
                    std::to_string(e) + ")");
  }
}

}  // namespace

std::string_view to_string(CorpusVerdict verdict) {
  switch (verdict) {
    case CorpusVerdict::kRight:
      return "right";
    case CorpusVerdict::kRefused:
      return "refused";
    case CorpusVerdict::kRefusalUnquoted:
      return "refusal_unquoted";
    case CorpusVerdict::kMisreadCaught:
      return "misread_caught";
    case CorpusVerdict::kSilentMisread:
      return "silent_misread";
    case CorpusVerdict::kTwinFailed:
      return "twin_failed";
  }
  return "?";
}

std::vector<std::string> work_mismatches(const CorpusWork& expected,
                                         const planner::WorkSummary& actual) {
  std::vector<std::string> out;
  compare("dug at", expected.dug, actual.dug, out);
  compare("delivered to", expected.delivered, actual.soil, out);
  compare("loaded into", expected.loaded, actual.loaded, out);
  compare("dumps of", expected.dumps, actual.dumps, out);
  compare("left in the bed of", expected.beds, actual.beds, out);
  for (const auto& [machine, place] : expected.final_places) {
    const auto it = actual.places.find(machine);
    const std::string at = it == actual.places.end() ? "no place" : it->second;
    if (at != place) out.push_back(machine + " ends at " + at + " (expected " + place + ")");
  }
  return out;
}

Scenario scenario_of(const CorpusEntry& entry, double bucket_m3) {
  Scenario s;
  s.file = entry.file;
  s.id = entry.id;
  s.category = entry.category;
  s.instruction = entry.instruction;
  s.site = entry.site;
  s.time_limit_s = 1800;
  if (!entry.work) return s;
  const CorpusWork& w = *entry.work;
  Criteria& c = s.criteria;
  // Digging moves more than it carries (the cut face slumps): a dug place loses at
  // least a third of a bucket per load.
  if (w.dug) {
    for (const auto& [place, n] : *w.dug)
      c.soil.push_back({place, std::nullopt, -n * bucket_m3 / 3});
  }
  if (w.delivered) {
    for (const auto& [place, n] : *w.delivered)
      c.soil.push_back({place, n * bucket_m3 / 2, (n + 0.5) * bucket_m3});
  }
  if (w.dumps) {
    std::map<std::string, int> dumps = *w.dumps;
    if (w.loaded) {
      for (const auto& [truck, n] : *w.loaded) dumps.emplace(truck, 0);
    }
    for (const auto& [truck, n] : dumps) {
      const int loads = w.loaded ? count_in(*w.loaded, truck) : n;
      // Each dump at least half a bucket: a trip carries one at least, and trips need not
      // carry alike ("the first with three buckets, the second with one"); what they carry
      // in all is judged at the places it is delivered to.
      c.loads.push_back({truck, n, n > 0 ? std::min(loads, n) * bucket_m3 / (2.0 * n) : 0});
    }
  }
  if (w.beds) {
    for (const auto& [truck, n] : *w.beds)
      c.beds.push_back({truck, n * bucket_m3 / 2, (n + 0.5) * bucket_m3});
  }
  c.final_places = w.final_places;
  return s;
}

CorpusSite corpus_site(site::Site site) {
  CorpusSite out{std::move(site), 0.8};
  for (const site::Machine& m : out.site.machines) {
    if (m.type == site::MachineType::kExcavator) {
      out.bucket_m3 = twin::load_excavator(m.urdf).bucket_capacity_m3;
      break;
    }
  }
  return out;
}

CorpusOutcome judge_entry(const CorpusEntry& entry, const CorpusSite& corpus_site, bool rehearse,
                          const Stage1& stage1) {
  const site::Site& site = corpus_site.site;
  const double bucket_m3 = corpus_site.bucket_m3;
  CorpusOutcome out;
  out.category = entry.category;
  out.id = entry.id;
  out.instruction = entry.instruction;
  const Scenario scenario = scenario_of(entry, bucket_m3);
  const PlanOutcome plan = plan_scenario(scenario, site, stage1);
  const std::string refusal = joined(plan.errors);
  if (plan.work) out.plan_work = plan.work->text();
  if (!entry.work) {
    if (plan.planned && plan.verified) {
      out.verdict = CorpusVerdict::kSilentMisread;
      out.detail = "planned where a refusal was expected: " + out.plan_work;
      return out;
    }
    std::vector<std::string> missing;
    for (const std::string& word : entry.refuse) {
      if (lower(refusal).find(lower(word)) == std::string::npos)
        missing.push_back("'" + word + "'");
    }
    out.verdict = missing.empty() ? CorpusVerdict::kRight : CorpusVerdict::kRefusalUnquoted;
    out.detail = missing.empty() ? refusal : "does not quote " + joined(missing) + ": " + refusal;
    return out;
  }
  if (!plan.planned || !plan.work) {
    out.verdict = CorpusVerdict::kRefused;
    out.detail = refusal.empty() ? "no plan" : refusal;
    return out;
  }
  const std::vector<std::string> wrong = work_mismatches(*entry.work, *plan.work);
  if (!wrong.empty()) {
    out.verdict = plan.verified ? CorpusVerdict::kSilentMisread : CorpusVerdict::kMisreadCaught;
    out.detail = joined(wrong) + (plan.verified ? "" : " (refused: " + refusal + ")");
    return out;
  }
  if (!plan.verified) {
    out.verdict = CorpusVerdict::kRefused;
    out.detail = "its own verifier refused it: " + refusal;
    return out;
  }
  out.verdict = CorpusVerdict::kRight;
  if (!rehearse) return out;
  std::vector<TreeSource> trees;
  for (const auto& [machine, xml] : plan.trees) trees.push_back({machine + ".xml", xml});
  out.rehearsed = true;
  try {
    const JudgedRun run = rehearse_judged(scenario, site, trees, 0);
    if (!run.run.success) {
      out.verdict = CorpusVerdict::kTwinFailed;
      out.detail = run.run.reason;
    }
  } catch (const std::exception& e) {
    out.verdict = CorpusVerdict::kTwinFailed;
    out.detail = e.what();
  }
  return out;
}

nlohmann::json CorpusOutcome::to_json() const {
  return {{"category", category},       {"id", id},
          {"instruction", instruction}, {"verdict", std::string(rehearsal::to_string(verdict))},
          {"detail", detail},           {"plan_work", plan_work},
          {"rehearsed", rehearsed}};
}

CorpusOutcome corpus_outcome_from_json(const nlohmann::json& j) {
  CorpusOutcome o;
  o.category = j.value("category", "");
  o.id = j.value("id", "");
  o.instruction = j.value("instruction", "");
  const std::string v = j.value("verdict", "");
  for (CorpusVerdict k :
       {CorpusVerdict::kRight, CorpusVerdict::kRefused, CorpusVerdict::kRefusalUnquoted,
        CorpusVerdict::kMisreadCaught, CorpusVerdict::kSilentMisread, CorpusVerdict::kTwinFailed}) {
    if (to_string(k) == v) o.verdict = k;
  }
  o.detail = j.value("detail", "");
  o.plan_work = j.value("plan_work", "");
  o.rehearsed = j.value("rehearsed", false);
  return o;
}

CorpusTable tabulate_corpus(const std::vector<CorpusOutcome>& outcomes) {
  CorpusTable t;
  for (const CorpusOutcome& o : outcomes) {
    for (CorpusTable::Row* row : {&t.categories[o.category], &t.all}) {
      ++row->entries;
      ++row->verdicts[o.verdict];
    }
    if (o.verdict != CorpusVerdict::kRight) t.not_right.push_back(o);
  }
  return t;
}

namespace {

std::string row_markdown(const std::string& name, const CorpusTable::Row& r) {
  auto n = [&](CorpusVerdict v) {
    const auto it = r.verdicts.find(v);
    return it == r.verdicts.end() ? 0 : it->second;
  };
  char share[16];
  std::snprintf(share, sizeof share, "%.2f",
                r.entries ? double(n(CorpusVerdict::kRight)) / r.entries : 0.0);
  return "| " + name + " | " + std::to_string(r.entries) + " | " + share + " | " +
         std::to_string(n(CorpusVerdict::kRefused)) + " | " +
         std::to_string(n(CorpusVerdict::kRefusalUnquoted)) + " | " +
         std::to_string(n(CorpusVerdict::kMisreadCaught)) + " | " +
         std::to_string(n(CorpusVerdict::kSilentMisread)) + " | " +
         std::to_string(n(CorpusVerdict::kTwinFailed)) + " |\n";
}

}  // namespace

std::string CorpusTable::to_markdown() const {
  std::string md =
      "| category | entries | right | refused | refusal unquoted | misread, caught | silent "
      "misread | failed on the twin |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& [name, row] : categories) md += row_markdown(name, row);
  md += row_markdown("**all**", all);
  if (!not_right.empty()) md += "\nNot right:\n\n";
  for (const CorpusOutcome& o : not_right) {
    md += "- " + o.id + " (" + std::string(rehearsal::to_string(o.verdict)) + ") \"" +
          o.instruction + "\": " + o.detail + "\n";
  }
  return md;
}

nlohmann::json CorpusTable::to_json() const {
  auto row = [](const Row& r) {
    nlohmann::json j = {{"entries", r.entries}};
    for (const auto& [v, n] : r.verdicts) j[std::string(rehearsal::to_string(v))] = n;
    return j;
  };
  nlohmann::json j = {{"all", row(all)}, {"categories", nlohmann::json::object()}};
  for (const auto& [name, r] : categories) j["categories"][name] = row(r);
  j["not_right"] = nlohmann::json::array();
  for (const CorpusOutcome& o : not_right) j["not_right"].push_back(o.to_json());
  return j;
}

}  // namespace tandem::rehearsal
