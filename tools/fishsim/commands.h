#pragma once
// The fishsim subcommands. Each Register* adds its subcommand to the app; the callback runs it
// and stores the process exit status in *exit_code.

#include <CLI/CLI.hpp>
#include <iostream>

#include "fish/config/scenario.h"

namespace fishsim {

/// Exit statuses shared by every subcommand.
inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitDiverged = 3;

/// Prints a loaded scenario's warnings to stderr, one "fishsim: warning: ..." line each.
inline void PrintScenarioWarnings(const fish::config::ScenarioDef& scenario) {
  for (const std::string& w : scenario.warnings) std::cerr << "fishsim: warning: " << w << "\n";
}

void RegisterInfo(CLI::App& app, int* exit_code);
void RegisterSwim(CLI::App& app, int* exit_code);
void RegisterStableDt(CLI::App& app, int* exit_code);
void RegisterRun(CLI::App& app, int* exit_code);
void RegisterGaitTable(CLI::App& app, int* exit_code);
void RegisterCompare(CLI::App& app, int* exit_code);
/// The display module's render and view (cmd_render.cpp, cmd_view.cpp; display_commands.h).
void RegisterRender(CLI::App& app, int* exit_code);
void RegisterView(CLI::App& app, int* exit_code);
/// The program's render and view, for `fishsim --help`: names and descriptions only (main() runs
/// them with RunDisplayCommand; cmd_display.cpp).
void RegisterDisplayCommands(CLI::App& app);
/// Whether `fishsim NAME ...` is one of the display module's commands (render, view).
bool IsDisplayCommand(const char* name);
/// Runs `argv[0] render|view ARGS...` in the display module, loaded on first use, and returns
/// the exit status (kExitBadInput, with one message naming the files tried, if it cannot load).
int RunDisplayCommand(int argc, const char* const* argv);
void RegisterBench(CLI::App& app, int* exit_code);
void RegisterTune(CLI::App& app, int* exit_code);
void RegisterSweep(CLI::App& app, int* exit_code);
void RegisterInit(CLI::App& app, int* exit_code);
void RegisterFourier(CLI::App& app, int* exit_code);

}  // namespace fishsim
