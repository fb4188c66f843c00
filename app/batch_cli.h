#pragma once
// The batch side of the command line: a folder output (or several views) turned
// into model jobs, run on worker threads with progress, failures reported one line
// each, a summary, the --report file, and a clean stop on SIGINT/SIGTERM.

#include "hatch/output/write.h"
#include "options.h"
#include "progress.h"

// The writers' parameters from the options (--dpi, --preview-travel).
hatch::OutputParams outputParams(const CliOptions& opt);

// True when -o names a folder: it ends in '/' or is an existing folder.
bool isFolderOutput(const std::string& output);

// Runs the batch; returns the exit code (0 all rendered or skipped, 1 anything
// failed, 2 bad usage found before any work, 130/143 interrupted).
int runBatch(const CliOptions& opt, const hatch::RenderParams& params, Console& console);
