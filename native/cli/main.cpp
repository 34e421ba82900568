// The semcollapse command-line tool: `simplify` turns a dense mesh and a labeled
// point cloud into a structured mesh, `evaluate` measures a result with the
// paper's metrics (section 7, Table 1), `mesh` makes a mesh of a classified cloud.
//
// Exit codes: 0 success, 1 failure (bad input file, I/O), 2 command-line
// mistake, 130 cancelled by Ctrl-C. Every failure is one line on stderr.
//
// The parts: options (parsing, --help layout, params.def options), progress_display
// (progress on stderr, Ctrl-C), simplify, evaluate and mesh (the commands), io_report (what
// both read and print), georef (PROJ for --crs).

#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "options.hpp"
#include "progress_display.hpp"
#include "semcollapse/errors.hpp"
#include "semcollapse/version.hpp"

using namespace semcollapse_cli;

namespace {

const char* const kUsage =
    "usage: semcollapse COMMAND [options]\n"
    "\n"
    "Semantic edge collapse: simplifies a dense mesh guided by a labeled point cloud into a\n"
    "structured mesh, one continuous mesh whose faces each carry one semantic class and whose\n"
    "edges follow the label boundaries.\n"
    "\n"
    "commands:\n"
    "  simplify MESH POINTS -o OUT.ply   simplify MESH into a structured mesh\n"
    "  evaluate ORIGINAL POINTS RESULT   the paper's metrics of a structured mesh\n"
    "  mesh POINTS -o MESH.ply           a first-surface mesh (TIN) of a classified cloud\n"
    "\n"
    "semcollapse COMMAND --help shows a command's options; semcollapse --version its version.\n"
    "A whole city in tiles on Dask: python3 -m semcollapse tiles MESH POINTS -o OUT.ply --ratio R.\n";

int run(const std::vector<std::string>& argv) {
  if (argv.empty()) throw UsageError("no command: simplify, evaluate or mesh");
  const std::string& command = argv[0];
  const std::vector<std::string> rest(argv.begin() + 1, argv.end());
  if (command == "simplify") return simplify_command(rest);
  if (command == "evaluate") return evaluate_command(rest);
  if (command == "mesh") return mesh_command(rest);
  if (command == "--help" || command == "-h") {
    std::cout << kUsage;
    return 0;
  }
  if (command == "--version") {
    std::cout << "semcollapse " << sc::kVersion << "\n";
    return 0;
  }
  throw UsageError("unknown command '" + command + "': simplify, evaluate or mesh");
}

int fail(const std::string& message, int code) {
  std::string line = message;
  std::replace(line.begin(), line.end(), '\n', ' ');  // one line, whatever the library said
  std::cerr << "semcollapse: error: " << line << std::endl;
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  cancel_on_interrupt();
  try {
    return run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const UsageError& e) {
    return fail(std::string(e.what()) + " (see --help)", 2);
  } catch (const sc::Cancelled&) {
    return fail("cancelled", 130);
  } catch (const std::exception& e) {
    // After a Ctrl-C, a failure it caused (a read interrupted, say) is the cancellation.
    return g_progress.cancelled() ? fail("cancelled", 130) : fail(e.what(), 1);
  }
}
