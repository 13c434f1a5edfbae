#include "planner/sequence/effect_inference.hpp"

#include <algorithm>
#include <cctype>
#include <set>

namespace tandem::planner {
namespace {

using Predicate = FlagMeaning::Predicate;
using site::MachineType;

using Words = std::vector<std::string>;

// Lower-case alphanumeric runs; a letter-digit boundary splits too ("truck2").
Words words_of(std::string_view text) {
  Words out;
  std::string current;
  auto flush = [&] {
    if (!current.empty()) out.push_back(current);
    current.clear();
  };
  for (char raw : text) {
    const auto c = static_cast<unsigned char>(raw);
    if (!std::isalnum(c)) {
      flush();
      continue;
    }
    const bool digit = std::isdigit(c) != 0;
    if (!current.empty() &&
        digit != (std::isdigit(static_cast<unsigned char>(current.back())) != 0)) {
      flush();  // "truck2" -> truck, 2; "mst110cr" -> mst, 110, cr
    }
    current += static_cast<char>(std::tolower(c));
  }
  flush();
  return out;
}

// The "True when ..." part of a description: drop the clause that says when it is false.
std::string_view true_clause(std::string_view description) {
  std::string lower(description);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  std::size_t pos = 0;
  while ((pos = lower.find("false", pos)) != std::string::npos) {
    const bool word_start = pos == 0 || !std::isalnum(static_cast<unsigned char>(lower[pos - 1]));
    if (word_start) {
      const std::size_t cut = lower.find_last_of(";.,", pos);
      return description.substr(0, cut == std::string::npos ? pos : cut);
    }
    pos += 5;
  }
  return description;
}

bool has(const Words& w, std::initializer_list<std::string_view> any) {
  return std::any_of(w.begin(), w.end(), [&](const std::string& x) {
    return std::find(any.begin(), any.end(), x) != any.end();
  });
}

const std::initializer_list<std::string_view> kDone = {
    "done", "complete", "completed", "finished", "finish", "end", "ended", "over", "ok"};

// Index words: "2", "two", "second", "2nd".
int index_of(const std::string& w) {
  static const std::pair<std::string_view, int> kWords[] = {
      {"one", 1}, {"first", 1}, {"1st", 1},   {"two", 2}, {"second", 2},
      {"2nd", 2}, {"three", 3}, {"third", 3}, {"3rd", 3}};
  const auto is_digit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
  if (!w.empty() && w.size() < 4 && std::all_of(w.begin(), w.end(), is_digit)) {
    return std::stoi(w);
  }
  for (const auto& [word, n] : kWords) {
    if (w == word) return n;
  }
  return 0;
}

// The trailing index of a site id or model name ("dump_truck_2" -> 2), or 0.
int trailing_index(const std::string& id) {
  const Words w = words_of(id);
  if (w.empty() || !std::isdigit(static_cast<unsigned char>(w.back()[0]))) return 0;
  return index_of(w.back());
}

struct MachineMention {
  std::set<std::string> ids;           ///< machines named unambiguously
  std::vector<std::string> ambiguous;  ///< type words without an index where several exist
};

// Finds machine mentions and erases their words so that "dump" in "dump truck" is not
// read as the dump site later.
MachineMention find_machines(Words& words, const site::Site& site) {
  struct Alias {
    Words words;
    MachineType type;
  };
  static const Alias kTypeWords[] = {
      {{"excavator"}, MachineType::kExcavator},
      {{"backhoe"}, MachineType::kExcavator},
      {{"zx"}, MachineType::kExcavator},
      {{"dump", "truck"}, MachineType::kDumpTruck},
      {{"dumptruck"}, MachineType::kDumpTruck},
      {{"truck"}, MachineType::kDumpTruck},
      {{"crawler", "carrier"}, MachineType::kDumpTruck},
      {{"carrier"}, MachineType::kDumpTruck},
      {{"mst"}, MachineType::kDumpTruck},
  };
  static const std::set<std::string> kModelNumbers = {"200", "110", "cr"};
  const auto is_digit_word = [](const std::string& w) {
    return std::isdigit(static_cast<unsigned char>(w[0])) != 0;
  };
  MachineMention out;
  std::size_t i = 0;
  while (i < words.size()) {
    const Alias* match = nullptr;
    for (const Alias& alias : kTypeWords) {
      if (i + alias.words.size() <= words.size() &&
          std::equal(alias.words.begin(), alias.words.end(), words.begin() + i)) {
        match = &alias;
        break;
      }
    }
    if (match == nullptr) {
      ++i;
      continue;
    }
    // Model numbers ("zx 200", "mst 110 cr") and an index ("truck 2", "second truck").
    std::size_t begin = i, end = i + match->words.size();
    while (end < words.size() && kModelNumbers.count(words[end])) ++end;
    int index = 0;
    if (end < words.size() && index_of(words[end]) > 0) {
      index = index_of(words[end++]);
    } else if (i > 0 && index_of(words[i - 1]) > 0 && !is_digit_word(words[i - 1])) {
      index = index_of(words[--begin]);
    }
    const std::vector<const site::Machine*> candidates = site.machines_of_type(match->type);
    const site::Machine* chosen = nullptr;
    for (const site::Machine* m : candidates) {
      if (index > 0 && (trailing_index(m->id) == index || trailing_index(m->model_name) == index)) {
        chosen = m;
      }
    }
    if (chosen == nullptr && candidates.size() == 1) chosen = candidates.front();
    if (chosen != nullptr) {
      out.ids.insert(chosen->id);
    } else if (!candidates.empty()) {
      out.ambiguous.push_back(match->words.front());
    }
    words.erase(words.begin() + static_cast<std::ptrdiff_t>(begin),
                words.begin() + static_cast<std::ptrdiff_t>(end));
    i = begin;
  }
  return out;
}

// Places whose distinctive words ("loading" of loading_site) all occur in `words`,
// best match first; their words are erased.
const site::Place* find_place(Words& words, const site::Site& site) {
  static const std::set<std::string> kGeneric = {"site", "point", "area", "zone", "the", "place"};
  const site::Place* best = nullptr;
  std::size_t best_score = 0;
  Words best_words;
  bool tie = false;
  for (const site::Place& p : site.places) {
    std::vector<Words> names = {words_of(p.name)};
    for (const std::string& s : p.synonyms) names.push_back(words_of(s));
    for (const Words& name : names) {
      Words distinctive;
      for (const std::string& w : name) {
        if (!kGeneric.count(w)) distinctive.push_back(w);
      }
      if (distinctive.empty()) continue;
      const bool all =
          std::all_of(distinctive.begin(), distinctive.end(), [&](const std::string& w) {
            return std::find(words.begin(), words.end(), w) != words.end();
          });
      if (!all) continue;
      if (distinctive.size() > best_score) {
        best = &p;
        best_score = distinctive.size();
        best_words = distinctive;
        tie = false;
      } else if (distinctive.size() == best_score && best != &p) {
        tie = true;
      }
    }
  }
  if (best == nullptr || tie) return nullptr;
  for (const std::string& w : best_words) {
    words.erase(std::find(words.begin(), words.end(), w));
  }
  return best;
}

const std::string* subject(const MachineMention& m, const site::Site& site, MachineType type) {
  const std::string* found = nullptr;
  for (const std::string& id : m.ids) {
    const site::Machine* machine = site.find_machine(id);
    if (machine != nullptr && machine->type == type) {
      if (found != nullptr) return nullptr;  // two of that type named
      found = &machine->id;
    }
  }
  return found;
}

}  // namespace

std::string FlagMeaning::phrase() const {
  switch (predicate) {
    case Predicate::kInitialPose:
      return machine + " is in its initial pose";
    case Predicate::kAt:
      return machine + " is at " + place;
    case Predicate::kLeft:
      return machine + " has left " + place;
    case Predicate::kLoaded:
      return machine + " is loaded";
    case Predicate::kDumped:
      return machine + " has dumped its load";
    case Predicate::kExcavated:
      return machine + " has finished excavating";
    case Predicate::kLeveled:
      return machine + " has finished leveling";
    case Predicate::kGathered:
      return machine + " has finished gathering";
  }
  return "?";
}

std::optional<FlagMeaning> read_flag_meaning(std::string_view flag, std::string_view description,
                                             const site::Site& site, std::string& why_not) {
  Words words = words_of(flag);
  for (std::string& w : words_of(true_clause(description))) words.push_back(std::move(w));
  words.erase(std::remove_if(words.begin(), words.end(),
                             [](const std::string& w) { return w == "flg" || w == "flag"; }),
              words.end());
  const MachineMention machines = find_machines(words, site);

  const auto need = [&](MachineType type, Predicate predicate,
                        std::string place = "") -> std::optional<FlagMeaning> {
    if (const std::string* id = subject(machines, site, type)) {
      return FlagMeaning{predicate, *id, std::move(place)};
    }
    const auto all = site.machines_of_type(type);
    if (all.size() == 1 && machines.ambiguous.empty()) {
      return FlagMeaning{predicate, all.front()->id, std::move(place)};
    }
    why_not = "it does not say which " + std::string(site::to_string(type)) + " it is about";
    return std::nullopt;
  };

  const bool done = has(words, kDone);
  if (has(words, {"loaded", "full"}) || (has(words, {"load", "loading"}) && done)) {
    return need(MachineType::kDumpTruck, Predicate::kLoaded);
  }
  if (has(words, {"dumped", "unloaded", "emptied", "empty", "released"}) ||
      (has(words, {"dump", "dumping", "unload", "unloading", "release", "releasing"}) && done)) {
    return need(MachineType::kDumpTruck, Predicate::kDumped);
  }
  if (has(words, {"excavated", "dug"}) ||
      (has(words, {"excavate", "excavation", "excavating", "dig", "digging"}) && done)) {
    return need(MachineType::kExcavator, Predicate::kExcavated);
  }
  if (has(words, {"leveled", "levelled", "flattened"}) ||
      (has(words, {"level", "leveling", "levelling", "flatten"}) && done)) {
    return need(MachineType::kExcavator, Predicate::kLeveled);
  }
  if (has(words, {"gathered"}) || (has(words, {"gather", "gathering"}) && done)) {
    return need(MachineType::kExcavator, Predicate::kGathered);
  }
  if (has(words, {"initial", "init", "home"}) && has(words, {"pose", "position", "posture"})) {
    return need(MachineType::kExcavator, Predicate::kInitialPose);
  }
  const site::Place* place = find_place(words, site);
  const bool left =
      has(words, {"left", "leave", "leaving", "departed", "departure", "away", "exited", "gone"});
  const bool at = has(words, {"at", "arrived", "arrival", "arrive", "arrives", "reached", "in",
                              "on", "parked", "stopped", "standing", "present", "there"});
  if (place == nullptr && (left || at)) {
    why_not = "it names no place of the site";
    return std::nullopt;
  }
  if (place != nullptr && (left || at)) {
    const Predicate p = left ? Predicate::kLeft : Predicate::kAt;
    // The subject is the one machine named; with none named, the only machine type
    // that drives to such places.
    if (machines.ids.size() == 1) return FlagMeaning{p, *machines.ids.begin(), place->name};
    const MachineType type = place->kind == site::PlaceKind::kExcavationPoint
                                 ? MachineType::kExcavator
                                 : MachineType::kDumpTruck;
    return need(type, p, place->name);
  }
  why_not =
      "its name and description say no state the planner knows (initial pose, at or "
      "left a place, loaded, dumped, excavated, leveled, gathered)";
  return std::nullopt;
}

std::vector<InferredEffect> infer_effects(const ActionSequence& sequence, const site::Site& site,
                                          std::string_view flag, const FlagMeaning& meaning) {
  std::vector<InferredEffect> out;
  const site::Machine* subject_machine = site.find_machine(meaning.machine);
  std::string place = subject_machine != nullptr ? subject_machine->initial_place : "";
  bool value = false;  // trees start with generated flags cleared
  auto emit = [&](std::size_t i, bool on_start, bool v) {
    if (v == value) return;
    value = v;
    out.push_back({i, on_start, Effect{std::string(flag), v, sequence.steps[i].location}});
  };
  for (std::size_t i = 0; i < sequence.steps.size(); ++i) {
    const Step& s = sequence.steps[i];
    const bool mine = s.machine() == meaning.machine;
    const std::string arg1 = s.arguments.size() > 1 ? s.arguments[1].value : "";
    const std::string arg2 = s.arguments.size() > 2 ? s.arguments[2].value : "";
    switch (meaning.predicate) {
      case Predicate::kInitialPose:
        if (mine && s.skill == "initial_pose")
          emit(i, false, true);
        else if (mine)
          emit(i, true, false);
        break;
      case Predicate::kAt:
        if (mine && s.skill == "move") emit(i, arg1 != meaning.place, arg1 == meaning.place);
        break;
      case Predicate::kLeft:
        if (mine && s.skill == "move") {
          if (place == meaning.place && arg1 != meaning.place) emit(i, false, true);
          // Heading back, the machine no longer keeps the place clear.
          if (arg1 == meaning.place) emit(i, true, false);
        }
        break;
      case Predicate::kLoaded:
        if (s.skill == "excavate_and_release" && arg2 == meaning.machine) emit(i, false, true);
        if (mine && s.skill == "dump_soil") emit(i, false, false);
        break;
      case Predicate::kDumped:
        if (mine && s.skill == "dump_soil") emit(i, false, true);
        if (s.skill == "excavate_and_release" && arg2 == meaning.machine) emit(i, true, false);
        break;
      case Predicate::kExcavated:
      case Predicate::kLeveled:
      case Predicate::kGathered: {
        const char* skill = meaning.predicate == Predicate::kExcavated ? "excavate_and_release"
                            : meaning.predicate == Predicate::kLeveled ? "level"
                                                                       : "gather";
        if (mine && s.skill == skill) {
          emit(i, true, false);
          emit(i, false, true);
        }
        break;
      }
    }
    if (mine && s.skill == "move") place = arg1;
  }
  return out;
}

}  // namespace tandem::planner
