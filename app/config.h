#pragma once
// --config FILE|PRESET (TOML through CLI11's config support; the command line
// overrides it; unknown keys are usage errors naming the key and the file) and
// --print-config (the effective options as that same TOML).

#include <string>
#include <vector>

namespace CLI {
class App;
}

struct ConfigCli {
  std::string file;                   // the config file read (a preset resolved to its path)
  bool print = false;                 // --print-config
  std::vector<std::string> presetDirs;  // where --config NAME is looked up, in order
};

// Adds --config and --print-config to `app` (after every other option is defined)
// and keeps the options of one run (inputs, outputs, report, shard, threads...)
// out of the config files. `opt.presetDirs` must be set before parsing.
void defineConfigOptions(CLI::App& app, ConfigCli& opt);

// The effective options as TOML: every configurable option with its value (given
// on the command line, read from --config, or the default), each after its
// description as a comment; options without a value (and defaults excluded by a
// given option, such as --size by --paper) appear commented out.
std::string effectiveConfig(const CLI::App& app);

// The message for a CLI11 error raised while reading `file`: "FILE: unknown option
// 'KEY'" for a key hatch does not know, "FILE: KEY is not allowed in a config file"
// for the options of one run.
std::string configErrorMessage(const std::string& what, const std::string& file);

// A CLI11 error about an option's value (what: "--NAME: ..."), prefixed with "FILE: "
// when that option's value came from the config `file`, not from the command line.
std::string parseErrorMessage(const std::string& what, const std::string& file, int argc, char** argv);
