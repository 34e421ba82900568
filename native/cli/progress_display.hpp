// The run's progress on stderr and its cancellation by Ctrl-C.
#pragma once

#include "semcollapse/mesh.hpp"
#include "semcollapse/params.hpp"
#include "semcollapse/pipeline.hpp"
#include "semcollapse/progress.hpp"

namespace semcollapse_cli {

namespace sc = semcollapse;

/// The command's progress, cancelled by Ctrl-C from main() on: a lock-free atomic
/// store, safe in a signal handler. Reading, the run, the metrics and the write all
/// stop at it (the reading once done), so that every Ctrl-C ends in "cancelled".
extern sc::Progress g_progress;

/// The first Ctrl-C cancels; SA_RESETHAND makes a second one kill the process as
/// usual, should the command not respond.
void cancel_on_interrupt();

/// simplify() in a worker thread while this one shows progress.
sc::Result run_with_progress(const sc::Mesh& mesh, const sc::PointCloud& cloud, const sc::Params& params,
                             bool show_progress);

}  // namespace semcollapse_cli
