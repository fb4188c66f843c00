#include "config.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <sstream>

namespace {

namespace fs = std::filesystem;

// The options that belong to one run, not to a look: never read from nor printed to a config.
constexpr const char* kPerRun[] = {"models", "--output", "--camera-out", "--stats", "--verbose", "--version",
                                   "--jobs", "--threads", "--shard", "--report", "--skip-existing", "--quiet",
                                   "--frames"};

// A file as given, else the preset NAME (NAME.toml) in the first of `dirs` that has
// it; else a usage error saying where it looked.
std::string resolveConfig(const std::string& name, const std::vector<std::string>& dirs) {
  std::error_code ec;
  if (fs::is_regular_file(name, ec)) return name;
  fs::path file = name;
  if (file.extension() != ".toml") file += ".toml";
  std::string searched;
  if (file.filename() == file) {
    for (const std::string& dir : dirs) {
      if (fs::is_regular_file(fs::path(dir) / file, ec)) return (fs::path(dir) / file).string();
      searched += (searched.empty() ? "" : ", ") + dir;
    }
  }
  throw CLI::ValidationError("'" + name + "' is neither a file nor a preset" +
                             (searched.empty() ? "" : " (searched " + searched + ")"));
}

// True when `opt` was not given and an option it excludes was (--size when --paper is).
bool excludedByAGivenOption(const CLI::Option& opt) {
  if (opt.count() > 0) return false;
  for (const CLI::Option* other : opt.get_excludes())
    if (other->count() > 0) return true;
  return false;
}

// The option's value in TOML form, or "" when it has none.
std::string tomlValue(const CLI::Option& opt) {
  if (opt.count() > 0) return CLI::detail::ini_join(opt.reduced_results());
  if (excludedByAGivenOption(opt)) return "";
  if (!opt.get_default_str().empty()) return CLI::detail::convert_arg_for_ini(opt.get_default_str());
  if (opt.get_expected_min() == 0) return "false";  // a flag not given
  return "";
}

}  // namespace

void defineConfigOptions(CLI::App& app, ConfigCli& o) {
  for (const char* name : kPerRun) app.get_option(name)->configurable(false);
  app.set_config("--config", "",
                 "Read options from a TOML file (default: none), or a preset NAME: figure8, plotter-a4, poster "
                 "(looked up in PREFIX/share/hatch/presets beside the binary, then the source tree's data/presets); "
                 "the command line overrides it")
      ->type_name("FILE|NAME")
      ->transform([&o](const std::string& name) { return o.file = resolveConfig(name, o.presetDirs); });
  app.allow_config_extras(CLI::config_extras_mode::error);
  app.add_flag("--print-config", o.print,
               "Print the effective options (defaults, --config, the command line) as TOML on stdout and exit")
      ->configurable(false);
}

std::string effectiveConfig(const CLI::App& app) {
  std::ostringstream out;
  out << "# hatch options (hatch --print-config); read back with --config FILE.\n";
  for (const CLI::Option* opt : app.get_options()) {
    if (!opt->get_configurable() || opt->get_single_name().empty()) continue;
    out << "\n# " << opt->get_description() << "\n";
    const std::string value = tomlValue(*opt);
    if (value.empty()) out << "# " << opt->get_single_name() << " =  (not set)\n";
    else out << opt->get_single_name() << " = " << value << "\n";
  }
  return out.str();
}

std::string configErrorMessage(const std::string& what, const std::string& file) {
  const std::string extra = "INI was not able to parse ", notAllowed = ": This option is not allowed";
  if (what.rfind(extra, 0) == 0) {
    std::string key = what.substr(extra.size());
    if (key.size() > 3 && key.compare(key.size() - 3, 3, ".++") == 0)  // a [section] opens: hatch has none
      return file + ": unknown section [" + key.substr(0, key.size() - 3) + "]";
    return file + ": unknown option '" + key + "'";
  }
  if (size_t at = what.find(notAllowed); at != std::string::npos)
    return file + ": " + what.substr(0, at) + " is not allowed in a config file (give it on the command line)";
  return file + ": " + what;
}

std::string parseErrorMessage(const std::string& what, const std::string& file, int argc, char** argv) {
  if (file.empty() || what.rfind("--", 0) != 0) return what;
  const std::string option = what.substr(0, what.find_first_of(": "));
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == option || arg.rfind(option + "=", 0) == 0) return what;  // the command line's value
  }
  return file + ": " + what;
}
