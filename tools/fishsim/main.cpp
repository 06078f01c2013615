// fishsim: a simulator of a swimming fish after Tu & Terzopoulos (1994).

#include <CLI/CLI.hpp>

#include "fishsim/app_main.h"
#include "fishsim/commands.h"
#include "fishsim/version.h"

int main(int argc, char** argv) {
  // render and view parse their own arguments, in the display module (display_commands.h).
  if (argc > 1 && fishsim::IsDisplayCommand(argv[1])) return fishsim::RunDisplayCommand(argc, argv);
  CLI::App app{
      "fishsim " FISHSIM_VERSION
      ": the Tu & Terzopoulos biomechanical fish (23 nodes, 91 spring-damper units, 12 muscles)\n"
      "integrated with Tu's semi-implicit Euler scheme in water with Tu's face-force law.\n\n"
      "Units: the default fish is docs/model.md section m's, in Tu's length and mass units (body\n"
      "length 26, mass 107.03) with time in seconds. Frame: x forward, y up, z to the fish's\n"
      "right; a turn to the fish's left is positive yaw.\n\n"
      "Exit status: 0 done, 2 bad input, 3 the simulation diverged."};
  app.set_version_flag("--version", "fishsim " FISHSIM_VERSION);
  app.require_subcommand(1);
  int exit_code = fishsim::kExitOk;
  fishsim::RegisterInfo(app, &exit_code);
  fishsim::RegisterSwim(app, &exit_code);
  fishsim::RegisterStableDt(app, &exit_code);
  fishsim::RegisterRun(app, &exit_code);
  fishsim::RegisterGaitTable(app, &exit_code);
  fishsim::RegisterCompare(app, &exit_code);
  fishsim::RegisterDisplayCommands(app);
  fishsim::RegisterBench(app, &exit_code);
  fishsim::RegisterTune(app, &exit_code);
  fishsim::RegisterSweep(app, &exit_code);
  fishsim::RegisterInit(app, &exit_code);
  fishsim::RegisterFourier(app, &exit_code);
  return fishsim::ParseAndRun(app, argc, argv, &exit_code);
}
