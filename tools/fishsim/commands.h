#pragma once
// The fishsim subcommands. Each Register* adds its subcommand to the app; the callback runs it
// and stores the process exit status in *exit_code.

#include <CLI/CLI.hpp>

namespace fishsim {

/// Exit statuses shared by every subcommand.
inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitDiverged = 3;

void RegisterInfo(CLI::App& app, int* exit_code);
void RegisterSwim(CLI::App& app, int* exit_code);
void RegisterStableDt(CLI::App& app, int* exit_code);
void RegisterRun(CLI::App& app, int* exit_code);
void RegisterGaitTable(CLI::App& app, int* exit_code);
void RegisterCompare(CLI::App& app, int* exit_code);
void RegisterRender(CLI::App& app, int* exit_code);
void RegisterView(CLI::App& app, int* exit_code);
void RegisterBench(CLI::App& app, int* exit_code);

}  // namespace fishsim
