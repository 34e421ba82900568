// The command line's parsing: its mistakes (exit code 2), the commands' CLI11
// parsers in the project's --help layout, and the options derived from params.def.
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "semcollapse/errors.hpp"
#include "semcollapse/io.hpp"
#include "semcollapse/params.hpp"

namespace semcollapse_cli {

namespace sc = semcollapse;

/// A mistake on the command line: reported like any failure, with exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Runs `f`, turning the library's InputError into a UsageError: used where the
/// library checks a value that came straight from the command line.
template <class F>
auto from_command_line(F&& f) {
  try {
    return f();
  } catch (const sc::InputError& e) {
    throw UsageError(e.what());
  }
}

/// A command's parser: its files positional, help in the project's layout.
std::unique_ptr<CLI::App> command_parser(const std::string& name, const std::string& usage,
                                         std::vector<std::string>& files);

/// Parses `argv` with `app`; false when it printed --help instead.
bool parse(CLI::App& app, const std::vector<std::string>& argv);

/// Parses a command's `argv` into `args` (whose `files` take the positionals)
/// with the options `add_options` declares; false when it printed --help instead.
template <class Args>
bool parse_command(const std::string& name, const std::string& usage, const std::vector<std::string>& argv, Args& args,
                   void (*add_options)(CLI::App&, Args&)) {
  const auto app = command_parser(name, usage, args.files);
  add_options(*app, args);
  return parse(*app, argv);
}

/// Refuses a sign, which CLI11 would wrap around for an unsigned value.
extern const CLI::Validator kNonNegative;
/// Refuses NaN and infinity, which strtod accepts.
extern const CLI::Validator kFinite;

using Overrides = std::vector<std::function<void(sc::Params&)>>;

/// The command-line option of one params.def row. Explicit options are kept as
/// overrides, applied over the preset wherever --preset appears.
void add_param_option(CLI::App& app, const sc::ParamInfo& info, Overrides& overrides);

/// --label-property and --class-map, the options every command reading points takes, in `group`.
void add_point_options(CLI::App& app, sc::PointReadOptions& read, const std::string& group);

/// --classes, in `group`: the class table (asprs, sum, generic or FILE.json) a command names and
/// colours the classes by, whose noise classes LAS and LAZ points leave out and whose merges the
/// class map holds; `use` says what the command uses the names and colours for.
void add_classes_option(CLI::App& app, std::string& classes, const std::string& use, const std::string& group);

/// The table --classes names (a table's name is a usage matter; a JSON file is an input, wrong in
/// itself: exit 1). `read` takes its noise classes, and its merges of the labels --class-map
/// leaves unmerged (--class-map's own merges win).
sc::ClassTable load_classes(const std::string& classes, sc::PointReadOptions& read);

}  // namespace semcollapse_cli
