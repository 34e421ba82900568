// The command line's parsing: see options.hpp.

#include "options.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <type_traits>
#include <variant>

namespace semcollapse_cli {

namespace {

/// --help in the project's layout: "-o, --output OUT.ply  help", our usage text
/// first, one section per option group, defaults in the help texts.
class HelpFormatter : public CLI::Formatter {
 public:
  explicit HelpFormatter(std::string usage) : usage_(std::move(usage)) { column_width(36); }
  std::string make_usage(const CLI::App*, std::string) const override { return usage_ + "\n"; }
  std::string make_description(const CLI::App*) const override { return ""; }
  std::string make_option_name(const CLI::Option* option, bool) const override {
    std::string names;
    for (const auto& s : option->get_snames()) names += "-" + s + ", ";
    for (const auto& l : option->get_lnames()) names += "--" + l + ", ";
    return names.substr(0, names.size() - 2);
  }
  std::string make_group(std::string group, bool positional, std::vector<const CLI::Option*> options) const override {
    return CLI::Formatter::make_group(group, positional, options).substr(1);  // one blank line between groups
  }
  std::string make_option_opts(const CLI::Option* option) const override {
    return option->get_option_text().empty() ? "" : " " + option->get_option_text();
  }

 private:
  std::string usage_;
};

template <class T>
std::string to_text(T value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

std::unique_ptr<CLI::App> command_parser(const std::string& name, const std::string& usage,
                                         std::vector<std::string>& files) {
  auto app = std::make_unique<CLI::App>("", "semcollapse " + name);
  app->formatter(std::make_shared<HelpFormatter>(usage));
  app->set_help_flag();  // added last by parse(), to come last in --help
  app->add_option("files", files)->group("");  // hidden: the usage text names them
  return app;
}

bool parse(CLI::App& app, const std::vector<std::string>& argv) {
  app.set_help_flag("-h, --help", "this help")->group("Help");
  for (const std::string& arg : argv) {  // CLI11 reads "--switch=value" as a switch set to value
    const CLI::Option* option = app.get_option_no_throw(arg.substr(0, arg.find('=')));
    if (arg.rfind("--", 0) == 0 && arg.find('=') != std::string::npos && option && option->get_expected_max() == 0)
      throw UsageError(arg.substr(0, arg.find('=')) + " takes no value");
  }
  std::vector<std::string> reversed(argv.rbegin(), argv.rend());  // CLI11 takes them last first
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return false;
  } catch (const CLI::ParseError& e) {
    throw UsageError(e.what());
  }
  return true;
}

const CLI::Validator kNonNegative(
    [](std::string& text) {
      return text.find('-') == std::string::npos ? "" : "expects a non-negative integer, not '" + text + "'";
    },
    "");

const CLI::Validator kFinite(
    [](std::string& text) {
      return std::isfinite(std::strtod(text.c_str(), nullptr)) ? "" : "expects a finite number, not '" + text + "'";
    },
    "");

// Infinity is a value some parameters document ("inf: off"); Params::validate refuses it elsewhere.
const CLI::Validator kNumber(
    [](std::string& text) {
      return std::isnan(std::strtod(text.c_str(), nullptr)) ? "expects a number, not '" + text + "'" : "";
    },
    "");

void add_param_option(CLI::App& app, const sc::ParamInfo& info, Overrides& overrides) {
  const bool stop = info.group == sc::ParamGroup::Stop;  // 0 or inf means "off": no default shown
  std::visit(
      [&](auto member) {
        using T = std::decay_t<decltype(sc::Params{}.*member)>;
        const T fallback = sc::Params{}.*member;
        CLI::Option* option = nullptr;
        if constexpr (std::is_same_v<T, bool>) {  // a switch turns its default over
          option = app.add_flag_callback(
              info.option, [&overrides, member, fallback] { overrides.push_back([=](sc::Params& p) { p.*member = !fallback; }); },
              std::string(fallback ? "turns off: " : "") + info.help);
        } else if constexpr (std::is_enum_v<T>) {  // one of the names of its values
          const auto& names = sc::EnumNames<T>::names;
          std::string choices;
          for (const char* name : names) choices += (choices.empty() ? "" : "|") + std::string(name);
          const char* field = info.name;
          option = app.add_option_function<std::string>(
                          info.option,
                          [&overrides, member, field](const std::string& text) {
                            const T value = sc::parse_enum<T>(field, text);
                            overrides.push_back([=](sc::Params& p) { p.*member = value; });
                          },
                          std::string(info.help) + " [" + sc::enum_name(fallback) + "]")
                       ->option_text(choices)
                       ->check(CLI::IsMember(std::vector<std::string>(names.begin(), names.end())));
        } else {
          option = app.add_option_function<T>(
                          info.option, [&overrides, member](const T& value) { overrides.push_back([=](sc::Params& p) { p.*member = value; }); },
                          std::string(info.help) + (stop ? "" : " [" + to_text(fallback) + "]"))
                       ->option_text(std::is_floating_point_v<T> ? "X" : "N");
          if constexpr (std::is_floating_point_v<T>) option->check(kNumber);
          if constexpr (std::is_unsigned_v<T>) option->check(kNonNegative);
        }
        option->group(sc::group_title(info.group));
      },
      info.member);
}

void add_point_options(CLI::App& app, sc::PointReadOptions& read, const std::string& group) {
  app.add_option("--label-property", read.label_property, "point property holding the labels (default: auto-detect)")
      ->option_text("NAME")->group(group);
  app.add_option_function<std::string>(
         "--class-map",
         [&read](const std::string& text) { read.class_map = from_command_line([&] { return sc::parse_class_map(text); }); },
         "classes merged as the points are read, over the class table's merges, A,B,...=C joined by ';' "
         "(ASPRS vegetation: 3,4,5=4)")
      ->option_text("MAP")->group(group);
}

void add_classes_option(CLI::App& app, std::string& classes, const std::string& use, const std::string& group) {
  app.add_option("--classes", classes,
                 "class table for " + use + ", the noise classes LAS/LAZ points leave out (asprs: 7, 18) and "
                 "the merges (JSON \"merge\"): asprs, sum, generic or FILE.json [asprs]")
      ->option_text("asprs|sum|generic|FILE.json")->group(group);
}

sc::ClassTable load_classes(const std::string& classes, sc::PointReadOptions& read) {
  const sc::ClassTable table = std::filesystem::path(classes).extension() == ".json"
                                   ? sc::ClassTable::from_json(classes)
                                   : from_command_line([&] { return sc::ClassTable::named(classes); });
  read.noise_labels = table.noise_labels();
  for (const auto& [label, into] : table.class_map()) read.class_map.emplace(label, into);
  return table;
}

}  // namespace semcollapse_cli
