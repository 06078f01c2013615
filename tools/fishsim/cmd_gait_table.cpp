// fishsim gait-table: the gait figures of a swim scenario over a range of speed commands, as a
// Markdown table (default), CSV (--csv) or JSON (--json).

#include <charconv>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "fish/config/scenario.h"
#include "fish/world/run.h"
#include "fishsim/commands.h"

namespace fishsim {
namespace {

// The options' storage, owned by the callback (which the app keeps until it is destroyed).
struct GaitTableArgs {
  std::string scenario;
  std::vector<double> speeds{0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
  std::vector<std::string> sets;
  bool csv = false;
  bool json = false;
};

// The table's figures: summary.json key and Markdown heading.
struct Column {
  const char* key;
  const char* heading;
  const char* format;
};
constexpr Column kColumns[] = {
    {"mean_speed_bl_per_s", "speed (BL/s)", "%.3f"},
    {"tail_beat_frequency_hz", "tail beat (Hz)", "%.2f"},
    {"tail_beat_amplitude_bl", "amplitude (BL p-p)", "%.3f"},
    {"stride_length_bl", "stride (BL/beat)", "%.3f"},
    {"strouhal", "Strouhal", "%.2f"},
    {"tail_excursion_bl", "excursion, world (BL p-p)", "%.3f"},
    {"strouhal_world", "Strouhal, world", "%.2f"},
    {"slip", "slip U/V", "%.3f"},
    {"heading_change_deg", "heading change (deg)", "%.2f"},
};

// One speed command's row: its figures (null when absent), or why it diverged.
struct Row {
  double speed = 0;
  std::string failure;  // "" when it ran to the end
  nlohmann::ordered_json figures;
  nlohmann::ordered_json steady_from_s;  // null: not steady
};

// A row's figure, or null when the row has none (it diverged).
nlohmann::ordered_json Figure(const Row& r, const char* key) {
  return r.figures.is_object() && r.figures.contains(key) ? r.figures.at(key)
                                                          : nlohmann::ordered_json(nullptr);
}

std::string Num(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

void PrintMarkdown(const std::vector<Row>& rows) {
  std::printf("| speed command |");
  for (const Column& c : kColumns) std::printf(" %s |", c.heading);
  std::printf(" steady from (s) |\n|---|");
  for (size_t k = 0; k < std::size(kColumns); ++k) std::printf("---|");
  std::printf("---|\n");
  for (const Row& r : rows) {
    if (!r.failure.empty()) {
      // The failure in the first figure's cell, the other figures' cells and "steady from" empty.
      std::printf("| %.2f | diverged: %s |", r.speed, r.failure.c_str());
      for (size_t k = 1; k <= std::size(kColumns); ++k) std::printf(" |");
      std::printf("\n");
      continue;
    }
    std::printf("| %.2f |", r.speed);
    for (const Column& c : kColumns) {
      const nlohmann::ordered_json v = Figure(r, c.key);
      if (v.is_number()) {
        std::printf(" ");
        std::printf(c.format, v.get<double>());
        std::printf(" |");
      } else {
        std::printf(" |");
      }
    }
    if (r.steady_from_s.is_null())
      std::printf(" not steady |\n");
    else
      std::printf(" %.1f |\n", r.steady_from_s.get<double>());
  }
}

// Numbers in shortest round-trip form; empty where absent.
void PrintCsv(const std::vector<Row>& rows) {
  std::printf("speed_command");
  for (const Column& c : kColumns) std::printf(",%s", c.key);
  std::printf(",steady_from_s,failure\n");
  for (const Row& r : rows) {
    std::printf("%s", Num(r.speed).c_str());
    for (const Column& c : kColumns) {
      const nlohmann::ordered_json v = Figure(r, c.key);
      std::printf(",%s", v.is_number() ? Num(v.get<double>()).c_str() : "");
    }
    std::string failure = r.failure;
    for (char& ch : failure)
      if (ch == ',' || ch == '\n') ch = ';';
    std::printf(",%s,%s\n",
                r.steady_from_s.is_null() ? "" : Num(r.steady_from_s.get<double>()).c_str(),
                failure.c_str());
  }
}

void PrintJson(const std::vector<Row>& rows) {
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (const Row& r : rows) {
    nlohmann::ordered_json row{{"speed_command", r.speed}};
    for (const Column& c : kColumns) row[c.key] = Figure(r, c.key);
    row["steady_from_s"] = r.steady_from_s;
    row["failure"] =
        r.failure.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(r.failure);
    j.push_back(row);
  }
  std::cout << j.dump(2) << "\n";
}

}  // namespace

void RegisterGaitTable(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand(
      "gait-table",
      "run a swim scenario once per speed command (overriding schedule.0.speed) and print a\n"
      "table of steady-swimming speed, tail-beat frequency and amplitude (body frame),\n"
      "stride, Strouhal number, the tail's world-frame excursion and the Strouhal number from\n"
      "it, the slip (swimming speed over the body wave's), the net heading change and when the\n"
      "gait settled: Markdown, or CSV (--csv) or JSON\n"
      "(--json) with summary.json's key names (no files are written)");
  auto a = std::make_shared<GaitTableArgs>();
  cmd->add_option("SCENARIO", a->scenario, "swim scenario whose schedule entry 0 is a swim")
      ->required();
  cmd->add_option("--speeds", a->speeds, "speed commands, each in [0, 1] (comma-separated)")
      ->delimiter(',')
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--set", a->sets, "override a value, KEY.PATH=VALUE, as for run")->take_all();
  auto* csv_flag = cmd->add_flag("--csv", a->csv, "print CSV (one row per speed command)");
  cmd->add_flag("--json", a->json, "print a JSON array (one object per speed command)")
      ->excludes(csv_flag);
  cmd->callback([a, exit_code] {
    // Check the scenario once before printing anything.
    {
      auto sc = fish::config::LoadScenarioFile(a->scenario, a->sets);
      if (!sc.ok()) {
        std::cerr << sc.error().message << "\n";
        *exit_code = kExitBadInput;
        return;
      }
      PrintScenarioWarnings(sc.value());
      if (sc.value().schedule.empty() ||
          sc.value().schedule[0].action != fish::sim::Action::kSwim) {
        std::cerr << a->scenario
                  << ": gait-table needs a scenario whose schedule entry 0 is a swim\n";
        *exit_code = kExitBadInput;
        return;
      }
    }
    std::vector<Row> rows;
    for (double v : a->speeds) {
      std::vector<std::string> all = a->sets;
      std::ostringstream os;
      os.precision(17);
      os << "schedule.0.speed=" << v;
      all.push_back(os.str());
      auto sc = fish::config::LoadScenarioFile(a->scenario, all);
      if (!sc.ok()) {
        std::cerr << sc.error().message << "\n";
        *exit_code = kExitBadInput;
        return;
      }
      fish::world::RunOptions opt;
      opt.out_dir.clear();
      auto run = fish::world::RunScenario(sc.value(), opt);
      if (!run.ok()) {
        std::cerr << a->scenario << ": " << run.error().message << "\n";
        *exit_code = kExitBadInput;
        return;
      }
      const fish::world::RunOutcome& r = run.value();
      const auto& s = r.summary;
      Row row;
      row.speed = v;
      if (r.exit_code != 0) {
        row.failure = s["failure"].get<std::string>();
        *exit_code = kExitDiverged;
      } else {
        for (const Column& c : kColumns) row.figures[c.key] = s[c.key];
        if (s["steady"].get<bool>()) row.steady_from_s = s["steady_window_s"][0];
      }
      rows.push_back(row);
    }
    if (a->csv)
      PrintCsv(rows);
    else if (a->json)
      PrintJson(rows);
    else
      PrintMarkdown(rows);
  });
}

}  // namespace fishsim
