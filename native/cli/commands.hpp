// The commands of the tool: each takes the arguments after its name and returns
// the exit code; a command-line mistake throws UsageError, a failure any other exception.
#pragma once

#include <string>
#include <vector>

namespace semcollapse_cli {

/// `semcollapse simplify`: a dense mesh and a labeled point cloud into a structured mesh.
int simplify_command(const std::vector<std::string>& argv);

/// `semcollapse evaluate`: the paper's metrics of a structured mesh.
int evaluate_command(const std::vector<std::string>& argv);

/// `semcollapse mesh`: a first-surface TIN of a classified cloud, for clouds without a mesh.
int mesh_command(const std::vector<std::string>& argv);

}  // namespace semcollapse_cli
