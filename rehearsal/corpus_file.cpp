#include "rehearsal/corpus_file.hpp"

#include <algorithm>

#include "common/file_io.hpp"
#include "common/json_reader.hpp"
#include "site/site_loader.hpp"

namespace tandem::rehearsal {
namespace {

using nlohmann::json;

std::optional<std::map<std::string, int>> read_counts(common::JsonReader& in, const json& o,
                                                      const std::string& here, const char* key) {
  const json* m = in.member(o, here, key, false);
  if (m == nullptr) return std::nullopt;
  const std::string at = common::pointer_append(here, key);
  if (!in.expect_object(*m, at)) return std::nullopt;
  std::map<std::string, int> out;
  for (const auto& [name, v] : m->items()) {
    if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > 100) {
      in.error(common::pointer_append(at, name), "a whole number of bucket loads, 0 to 100");
      continue;
    }
    if (v.get<int>() > 0) out[name] = v.get<int>();
  }
  return out;
}

std::optional<CorpusWork> read_work(common::JsonReader& in, const json& o,
                                    const std::string& here) {
  const std::string at = common::pointer_append(here, "work");
  if (!in.expect_object(o, at)) return std::nullopt;
  in.check_keys(o, at, {"dug", "delivered", "loaded", "dumps", "beds", "final"});
  CorpusWork w;
  w.dug = read_counts(in, o, at, "dug");
  w.delivered = read_counts(in, o, at, "delivered");
  w.loaded = read_counts(in, o, at, "loaded");
  w.dumps = read_counts(in, o, at, "dumps");
  w.beds = read_counts(in, o, at, "beds");
  if (const json* f = in.member(o, at, "final", false);
      f && in.expect_object(*f, common::pointer_append(at, "final"))) {
    for (const auto& [machine, place] : f->items()) {
      if (!place.is_string()) {
        in.error(common::pointer_append(common::pointer_append(at, "final"), machine),
                 "a place name");
        continue;
      }
      w.final_places[machine] = place.get<std::string>();
    }
  }
  return w;
}

// Names in the expectation that the entry's site does not have.
void check_names(common::JsonReader& in, const CorpusEntry& e, const site::Site& site,
                 const std::string& here) {
  if (!e.work) return;
  const std::string at = common::pointer_append(here, "work");
  auto places = [&](const std::optional<std::map<std::string, int>>& m, const char* key) {
    if (!m) return;
    for (const auto& [name, n] : *m) {
      if (site.find_place(name) == nullptr)
        in.error(common::pointer_append(common::pointer_append(at, key), name),
                 "no place '" + name + "' on " + e.site.string());
    }
  };
  auto trucks = [&](const std::optional<std::map<std::string, int>>& m, const char* key) {
    if (!m) return;
    for (const auto& [name, n] : *m) {
      const site::Machine* t = site.find_machine(name);
      if (t == nullptr || t->type != site::MachineType::kDumpTruck)
        in.error(common::pointer_append(common::pointer_append(at, key), name),
                 "no dump truck '" + name + "' on " + e.site.string());
    }
  };
  places(e.work->dug, "dug");
  places(e.work->delivered, "delivered");
  trucks(e.work->loaded, "loaded");
  trucks(e.work->dumps, "dumps");
  trucks(e.work->beds, "beds");
  for (const auto& [machine, place] : e.work->final_places) {
    const std::string p = common::pointer_append(common::pointer_append(at, "final"), machine);
    if (site.find_machine(machine) == nullptr)
      in.error(p, "no machine '" + machine + "' on " + e.site.string());
    if (site.find_place(place) == nullptr)
      in.error(p, "no place '" + place + "' on " + e.site.string());
  }
}
}  // namespace

CorpusLoadResult load_corpus_file(const std::filesystem::path& file) {
  const std::optional<std::string> text = common::read_text_file(file);
  if (!text) {
    CorpusLoadResult out;
    common::JsonReader(file.string(), out.diagnostics).error("", "cannot read the file");
    return out;
  }
  return parse_corpus(*text, file);
}

CorpusLoadResult parse_corpus(std::string_view text, const std::filesystem::path& file) {
  CorpusLoadResult out;
  common::JsonReader in(file.string(), out.diagnostics);
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded()) {
    in.error("", "not JSON");
    return out;
  }
  if (!in.expect_object(j, "")) return out;
  in.check_keys(j, "", {"category", "description", "site", "entries"});
  const std::string category = in.string(j, "", "category", true).value_or("");
  const std::string default_site = in.string(j, "", "site", false).value_or("");
  const json* entries = in.array(j, "", "entries", true);
  if (entries == nullptr) return out;
  std::map<std::string, site::Site> sites;
  for (std::size_t i = 0; i < entries->size(); ++i) {
    const std::string here = "/entries/" + std::to_string(i);
    const json& o = (*entries)[i];
    if (!in.expect_object(o, here)) continue;
    in.check_keys(o, here, {"id", "instruction", "site", "work", "refuse", "note"});
    CorpusEntry e;
    e.file = file;
    e.category = category;
    e.id = in.string(o, here, "id", true).value_or("");
    e.instruction = in.string(o, here, "instruction", true).value_or("");
    e.site = in.string(o, here, "site", false).value_or(default_site);
    if (const json* w = in.member(o, here, "work", false)) e.work = read_work(in, *w, here);
    e.refuse = in.strings(o, here, "refuse", false).value_or(std::vector<std::string>{});
    if (o.contains("work") == o.contains("refuse"))
      in.error(here, "an entry states either the work it must do or the words its refusal quotes");
    if (e.site.empty()) {
      in.error(here, "no site: the entry or the file must name one");
      continue;
    }
    auto it = sites.find(e.site.string());
    if (it == sites.end()) {
      site::SiteLoadResult loaded = site::load_site_file(e.site);
      if (!loaded.site) {
        in.error(common::pointer_append(here, "site"),
                 "the site " + e.site.string() + " does not load");
        continue;
      }
      it = sites.emplace(e.site.string(), std::move(*loaded.site)).first;
    }
    check_names(in, e, it->second, here);
    out.entries.push_back(std::move(e));
  }
  return out;
}

CorpusLoadResult load_corpus(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) return load_corpus_file(dir);
  std::vector<std::filesystem::path> files;
  for (const auto& f : std::filesystem::directory_iterator(dir)) {
    if (f.path().extension() == ".json") files.push_back(f.path());
  }
  std::sort(files.begin(), files.end());
  CorpusLoadResult out;
  if (files.empty()) {
    out.diagnostics.push_back(
        {common::Severity::kError, dir.string(), 0, 0, "", "no corpus files (*.json) here"});
  }
  for (const auto& f : files) {
    CorpusLoadResult one = load_corpus_file(f);
    for (CorpusEntry& e : one.entries) out.entries.push_back(std::move(e));
    for (common::Diagnostic& d : one.diagnostics) out.diagnostics.push_back(std::move(d));
  }
  return out;
}
}  // namespace tandem::rehearsal
