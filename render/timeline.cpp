#include "render/timeline.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "render/html.hpp"

namespace tandem::render {
namespace {

constexpr double kWidth = 960, kLeft = 215, kRight = 12, kRow = 26, kAxis = 24;
const char* const kPalette[] = {"#4e79a7", "#f28e2b", "#59a14f", "#b07aa1", "#9c755f",
                                "#edc948", "#76b7b2", "#ff9da7", "#86bcb6", "#d37295"};

double x_of(double t, double end) {
  return kLeft + (end > 0 ? t / end : 0) * (kWidth - kLeft - kRight);
}

// A tick step of 1, 2 or 5 times a power of ten giving about eight ticks.
double tick_step(double end) {
  const double raw = std::max(end, 1.0) / 8;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10 * p;
}

std::string axis(double end, double top, double height) {
  std::string s;
  const double step = tick_step(end);
  for (double t = 0; t <= end + 1e-9; t += step) {
    const std::string x = fixed(x_of(t, end));
    s += "<line x1='" + x + "' y1='" + fixed(top) + "' x2='" + x + "' y2='" + fixed(top + height) +
         "' class='grid'/>";
    s += "<text x='" + x + "' y='" + fixed(top + height + 14) + "' class='tick'>" + fixed(t, 0) +
         " s</text>";
  }
  return s;
}

// Collisions, machines off the site and broken safety rules, as red lines over a chart.
std::string unsafe_marks(const rehearsal::RehearsalResult& r, double end, double top,
                         double height) {
  std::string s;
  const auto mark = [&](double t, const std::string& what) {
    const std::string x = fixed(x_of(t, end));
    s += "<line x1='" + x + "' y1='" + fixed(top) + "' x2='" + x + "' y2='" + fixed(top + height) +
         "' class='unsafe'><title>" + escape(fixed(t, 2) + " s: " + what) + "</title></line>";
  };
  for (const twin::Event& e : r.events) {
    if (rehearsal::is_unsafe(e))
      mark(e.time, e.kind + " " + e.part_a + (e.part_b.empty() ? "" : " / " + e.part_b));
  }
  for (const rehearsal::Violation& v : r.violations) mark(v.time, v.kind + ": " + v.detail);
  return s;
}

std::string svg_open(double height, const std::string& label) {
  return "<svg xmlns='http://www.w3.org/2000/svg' role='img' aria-label='" + escape(label) +
         "' width='" + fixed(kWidth, 0) + "' height='" + fixed(height, 0) + "' viewBox='0 0 " +
         fixed(kWidth, 0) + " " + fixed(height, 0) + "'>";
}

std::vector<std::string> machines_of(const rehearsal::RehearsalResult& r) {
  std::vector<std::string> out;
  for (const auto& [m, result] : r.tree_results) out.push_back(m);
  for (const rehearsal::ActionRecord& a : r.actions) {
    if (std::find(out.begin(), out.end(), a.machine) == out.end()) out.push_back(a.machine);
  }
  return out;
}

bool reads_flag(const std::string& xml, const std::string& flag) {
  for (std::size_t at = xml.find(flag); at != std::string::npos; at = xml.find(flag, at + 1)) {
    const auto word = [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
    };
    const bool before = at > 0 && word(xml[at - 1]);
    const bool after = at + flag.size() < xml.size() && word(xml[at + flag.size()]);
    if (!before && !after) return true;
  }
  return false;
}

}  // namespace

std::vector<Wait> waits_of(const rehearsal::RehearsalResult& r,
                           const std::map<std::string, std::string>& trees, double shortest_s) {
  std::vector<Wait> out;
  for (const std::string& m : machines_of(r)) {
    std::vector<const rehearsal::ActionRecord*> mine;
    for (const rehearsal::ActionRecord& a : r.actions) {
      if (a.machine == m && !a.plan_only) mine.push_back(&a);
    }
    const auto tree = trees.find(m);
    double free_from = 0;
    for (const rehearsal::ActionRecord* a : mine) {
      if (a->start - free_from >= shortest_s) {
        Wait w{m, free_from, a->start, {}};
        // The flags its tree reads whose last change before the action lies in the wait,
        // the latest of them (those within a tick of it).
        std::map<std::string, const rehearsal::FlagChange*> last;
        for (const rehearsal::FlagChange& f : r.flags) {
          if (!f.accepted || f.time > a->start + 1e-6) continue;
          // Its own writes (an effect of the action it starts) do not end its wait.
          if (f.writer == m) continue;
          if (tree != trees.end() && !reads_flag(tree->second, f.flag)) continue;
          last[f.flag] = &f;
        }
        double latest = -1;
        for (const auto& [name, f] : last) {
          if (f->time >= w.start - 1e-6) latest = std::max(latest, f->time);
        }
        for (const auto& [name, f] : last) {
          if (latest >= 0 && f->time >= latest - 0.15 && f->time >= w.start - 1e-6)
            w.released_by.push_back(name + " = " + f->value);
        }
        out.push_back(std::move(w));
      }
      free_from = std::max(free_from, a->end >= 0 ? a->end : r.sim_time_s);
    }
  }
  return out;
}

std::string gantt_svg(const rehearsal::RehearsalResult& r, const std::vector<Wait>& waits) {
  const std::vector<std::string> machines = machines_of(r);
  const double end = std::max(r.sim_time_s, 1.0);
  const double top = 8, height = kRow * static_cast<double>(machines.size());
  std::string s = svg_open(top + height + kAxis, "actions of each machine over time");
  s += axis(end, top, height);
  std::map<std::string, int> colour;
  for (std::size_t row = 0; row < machines.size(); ++row) {
    const double y = top + kRow * static_cast<double>(row);
    s += "<text x='4' y='" + fixed(y + kRow / 2 + 4) + "' class='label'>" + escape(machines[row]) +
         "</text>";
    for (const Wait& w : waits) {
      if (w.machine != machines[row]) continue;
      const double x0 = x_of(w.start, end), x1 = x_of(w.end, end);
      std::string why;
      for (const std::string& f : w.released_by) why += (why.empty() ? "" : ", ") + f;
      const std::string title = "waits " + fixed(w.start, 1) + "-" + fixed(w.end, 1) + " s" +
                                (why.empty() ? "" : " until " + why);
      s += "<rect x='" + fixed(x0) + "' y='" + fixed(y + 5) + "' width='" +
           fixed(std::max(1.0, x1 - x0)) + "' height='" + fixed(kRow - 10) +
           "' class='wait'><title>" + escape(title) + "</title></rect>";
      // As much of the label as fits the interval (about 5 px a character at 9 px).
      const std::size_t fits = static_cast<std::size_t>(std::max(0.0, (x1 - x0 - 6) / 5.2));
      if (!why.empty() && fits >= 6) {
        const std::string shown = why.size() <= fits ? why : why.substr(0, fits - 1) + "~";
        s += "<text x='" + fixed(x0 + 3) + "' y='" + fixed(y + kRow / 2 + 3) +
             "' class='waitlabel'>" + escape(shown) + "</text>";
      }
    }
    for (const rehearsal::ActionRecord& a : r.actions) {
      if (a.machine != machines[row] || a.plan_only) continue;
      const auto [it, fresh] = colour.emplace(a.command, static_cast<int>(colour.size()));
      (void)fresh;
      const double stop = a.end >= 0 ? a.end : r.sim_time_s;
      const double x0 = x_of(a.start, end), x1 = x_of(stop, end);
      const std::string title = a.command + " " + fixed(a.start, 1) + "-" + fixed(stop, 1) +
                                " s: " + a.status + (a.reason.empty() ? "" : " (" + a.reason + ")");
      s += "<rect x='" + fixed(x0) + "' y='" + fixed(y + 3) + "' width='" +
           fixed(std::max(1.0, x1 - x0)) + "' height='" + fixed(kRow - 6) + "' fill='" +
           kPalette[static_cast<std::size_t>(it->second) % std::size(kPalette)] + "' class='" +
           (a.status == "succeeded" || a.status == "running" ? "action" : "action failed") +
           "'><title>" + escape(title) + "</title></rect>";
    }
  }
  s += unsafe_marks(r, end, top, height);
  s += "</svg>";
  // A legend of the commands' colours.
  std::string legend = "<p class='legend'>";
  for (const auto& [command, k] : colour) {
    legend += "<span><i style='background:" +
              std::string(kPalette[static_cast<std::size_t>(k) % std::size(kPalette)]) + "'></i>" +
              escape(command) + "</span> ";
  }
  legend +=
      "<span><i class='waitkey'></i>waiting (labelled with the flags that ended it)</span> "
      "<span><i class='unsafekey'></i>collision or broken safety rule</span></p>";
  return s + legend;
}

std::string flags_svg(const rehearsal::RehearsalResult& r) {
  std::vector<std::string> names;
  for (const rehearsal::FlagChange& f : r.flags) {
    if (std::find(names.begin(), names.end(), f.flag) == names.end()) names.push_back(f.flag);
  }
  const double end = std::max(r.sim_time_s, 1.0);
  const double top = 8, row = 20, height = row * static_cast<double>(names.size());
  std::string s = svg_open(top + height + kAxis, "flag values over time");
  s += axis(end, top, height);
  for (std::size_t k = 0; k < names.size(); ++k) {
    const double y = top + row * static_cast<double>(k);
    s += "<text x='4' y='" + fixed(y + row / 2 + 4) + "' class='label small'>" + escape(names[k]) +
         "</text>";
    const rehearsal::FlagChange* held = nullptr;
    const auto segment = [&](const rehearsal::FlagChange& from, double until) {
      const double x0 = x_of(from.time, end), x1 = x_of(until, end);
      const std::string cls = from.value == "true" ? "on" : from.value == "false" ? "off" : "other";
      s += "<rect x='" + fixed(x0) + "' y='" + fixed(y + 3) + "' width='" +
           fixed(std::max(0.5, x1 - x0)) + "' height='" + fixed(row - 6) + "' class='" + cls +
           "'><title>" +
           escape(names[k] + " = " + from.value + " from " + fixed(from.time, 2) + " s (" +
                  from.writer + ")") +
           "</title></rect>";
    };
    for (const rehearsal::FlagChange& f : r.flags) {
      if (f.flag != names[k]) continue;
      if (!f.accepted) {
        const std::string x = fixed(x_of(f.time, end));
        s += "<line x1='" + x + "' y1='" + fixed(y) + "' x2='" + x + "' y2='" + fixed(y + row) +
             "' class='unsafe'><title>" +
             escape("refused: " + f.writer + " may not write " + f.flag + " = " + f.value) +
             "</title></line>";
        continue;
      }
      if (held != nullptr) segment(*held, f.time);
      held = &f;
    }
    if (held != nullptr) segment(*held, r.sim_time_s);
  }
  s += "</svg>";
  return s;
}

std::string counter_example_svg(const std::vector<std::string>& steps) {
  constexpr double kStep = 18;
  const double height = kStep * static_cast<double>(steps.size()) + 8;
  std::string s = svg_open(height, "the interleaving that shows the finding");
  s += "<line x1='12' y1='8' x2='12' y2='" + fixed(height - 8) + "' stroke='#999'/>";
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const double y = 4 + kStep * (static_cast<double>(k) + 0.5);
    const bool last = k + 1 == steps.size();
    s += "<circle cx='12' cy='" + fixed(y) + "' r='4' fill='" + (last ? "#d00" : "#4e79a7") +
         "'/><text x='24' y='" + fixed(y + 4) + "' class='label'>" + escape(steps[k]) + "</text>";
  }
  return s + "</svg>";
}

SoilSeries soil_series(const rehearsal::Replay& replay, const site::Site& site) {
  SoilSeries out;
  if (replay.nx < 1 || replay.ny < 1) return out;
  // Which coarse cells lie in each zone, found once.
  std::map<std::string, std::vector<std::size_t>> cells;
  for (const site::Place& p : site.places) {
    std::vector<std::size_t>& mine = cells[p.name];
    for (int j = 0; j < replay.ny; ++j) {
      for (int i = 0; i < replay.nx; ++i) {
        const site::Point2 c{replay.x0 + (i + 0.5) * replay.cell_m,
                             replay.y0 + (j + 0.5) * replay.cell_m};
        if (site::point_in_polygon(p.zone, c))
          mine.push_back(static_cast<std::size_t>(j * replay.nx + i));
      }
    }
  }
  std::set<double> times = {0.0, replay.end_time};
  for (const rehearsal::TerrainPatch& p : replay.patches) times.insert(p.time);
  std::vector<float> h = replay.initial;
  std::size_t next = 0;
  const double area = replay.cell_m * replay.cell_m;
  for (const double t : times) {
    for (; next < replay.patches.size() && replay.patches[next].time <= t + 1e-9; ++next) {
      const rehearsal::TerrainPatch& p = replay.patches[next];
      for (int j = 0; j < p.ny; ++j) {
        for (int i = 0; i < p.nx; ++i)
          h[static_cast<std::size_t>((p.j0 + j) * replay.nx + p.i0 + i)] =
              p.heights[static_cast<std::size_t>(j * p.nx + i)];
      }
    }
    out.times.push_back(t);
    for (const auto& [place, list] : cells) {
      double v = 0;
      for (const std::size_t c : list) v += std::max(0.0f, h[c]);
      out.m3[place].push_back(v * area);
    }
  }
  return out;
}

std::string soil_svg(const SoilSeries& series, double end_time) {
  const double end = std::max(end_time, 1.0);
  const double top = 8, height = 180;
  double most = 0;
  std::vector<std::string> places;
  for (const auto& [place, v] : series.m3) {
    const double high = v.empty() ? 0 : *std::max_element(v.begin(), v.end());
    const double low = v.empty() ? 0 : *std::min_element(v.begin(), v.end());
    if (high - low < 1e-3 && high < 1e-3) continue;  // a place soil never reaches
    places.push_back(place);
    most = std::max(most, high);
  }
  most = std::max(most * 1.1, 0.5);
  std::string s = svg_open(top + height + kAxis, "soil in each place over time");
  s += axis(end, top, height);
  for (int k = 0; k <= 4; ++k) {
    const double v = most * k / 4, y = top + height - height * k / 4;
    s += "<text x='" + fixed(kLeft - 6) + "' y='" + fixed(y + 4) + "' class='tick end'>" +
         fixed(v, 1) + " m3</text>";
  }
  std::string legend = "<p class='legend'>";
  for (std::size_t k = 0; k < places.size(); ++k) {
    const std::vector<double>& v = series.m3.at(places[k]);
    std::string points;
    for (std::size_t i = 0; i < v.size() && i < series.times.size(); ++i) {
      points += fixed(x_of(series.times[i], end)) + "," +
                fixed(top + height - height * v[i] / most) + " ";
    }
    const char* c = kPalette[k % std::size(kPalette)];
    s += "<polyline points='" + points + "' fill='none' stroke='" + c +
         "' stroke-width='2'><title>" + escape(places[k]) + "</title></polyline>";
    legend += "<span><i style='background:" + std::string(c) + "'></i>" + escape(places[k]) + " (" +
              fixed(v.front(), 2) + " to " + fixed(v.back(), 2) + " m3)</span> ";
  }
  s += "</svg>";
  return s + legend + "</p>";
}

}  // namespace tandem::render
