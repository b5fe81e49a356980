#include "usage_error.h"

#include <cctype>
#include <cstdlib>
#include <optional>

#include "apfm/nearest_name.h"

namespace apfm::cli {
namespace {

/// What walking the words of the command line found before CLI11's own verdict is read.
struct Walk {
  const CLI::App* command = nullptr;  ///< the deepest subcommand named
  std::string fault;                  ///< the first line it would print of its own, if any
};

std::vector<const CLI::App*> subcommandsOf(const CLI::App& app) {
  return app.get_subcommands([](const CLI::App* sub) { return !sub->get_name().empty(); });
}

const CLI::Option* findOption(const CLI::App& app, const std::string& name) {
  for (const CLI::Option* opt : app.get_options()) {
    if (opt->nonpositional() && opt->check_name(name)) return opt;
  }
  return nullptr;
}

bool hasPositionals(const CLI::App& app) {
  for (const CLI::Option* opt : app.get_options()) {
    if (!opt->nonpositional()) return true;
  }
  return false;
}

/// "apfm" for the top level, "apfm evaluate merge" for a subcommand.
std::string commandName(const CLI::App* app) {
  std::string name;
  for (; app && app->get_parent(); app = app->get_parent()) name = " " + app->get_name() + name;
  return "apfm" + name;
}

std::string listOf(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::vector<std::string> optionNames(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::Option* opt : app.get_options()) {
    for (const auto& l : opt->get_lnames()) names.push_back("--" + l);
    for (const auto& s : opt->get_snames()) names.push_back("-" + s);
  }
  return names;
}

std::vector<std::string> commandNames(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : subcommandsOf(app)) names.push_back(sub->get_name());
  return names;
}

bool looksLikeNumber(const std::string& word) {
  if (word.size() < 2 || word[0] != '-') return false;
  return std::isdigit(static_cast<unsigned char>(word[1])) || word[1] == '.';
}

std::string unknownOption(const CLI::App& app, const std::string& name) {
  std::string line = commandName(&app) + ": unknown option " + name;
  if (const auto near = nearestName(name, optionNames(app))) {
    return line + " (did you mean " + *near + "?)";
  }
  return line + " (" + commandName(&app) + " --help lists the options)";
}

std::string unknownCommand(const CLI::App& app, const std::string& word) {
  const std::vector<std::string> names = commandNames(app);
  std::string line = commandName(&app) + ": unknown command '" + word + "'";
  if (const auto near = nearestName(word, names)) return line + " (did you mean " + *near + "?)";
  return line + " (commands: " + listOf(names) + ")";
}

/// Follows `args` through the subcommands as CLI11 would, to learn which command they reach and
/// the first word no command knows.
Walk walk(const CLI::App& root, const std::vector<std::string>& args) {
  Walk w;
  w.command = &root;
  bool only_positionals = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& word = args[i];
    if (!only_positionals && word == "--") {
      only_positionals = true;
      continue;
    }
    const bool is_option =
        !only_positionals && word.size() > 1 && word[0] == '-' && !looksLikeNumber(word);
    if (is_option) {
      const std::size_t eq = word.find('=');
      std::string name = word.substr(0, eq);
      if (name.size() > 2 && name[1] != '-') name = name.substr(0, 2);  // -abc: -a first
      const CLI::Option* opt = findOption(*w.command, name);
      if (!opt) {
        if (w.fault.empty()) w.fault = unknownOption(*w.command, name);
        continue;
      }
      // The next word is this option's value, unless it came with "=".
      if (opt->get_type_size_max() > 0 && eq == std::string::npos && name.size() == word.size()) {
        ++i;
      }
      continue;
    }
    if (!only_positionals) {
      const CLI::App* next = nullptr;
      for (const CLI::App* sub : subcommandsOf(*w.command)) {
        if (sub->check_name(word)) next = sub;
      }
      if (next) {
        w.command = next;
        continue;
      }
    }
    if (hasPositionals(*w.command)) continue;
    if (w.fault.empty()) {
      w.fault = subcommandsOf(*w.command).empty()
                    ? commandName(w.command) + ": unexpected argument '" + word + "'"
                    : unknownCommand(*w.command, word);
    }
  }
  return w;
}

/// "--scan" from "--scan: ..." or "--scan is required".
std::string leadingName(const std::string& text, const std::string& stop) {
  const std::size_t at = text.find(stop);
  return at == std::string::npos ? std::string() : text.substr(0, at);
}

std::string whatTypeWants(const CLI::Option* opt) {
  std::string type = opt ? opt->get_type_name() : std::string();
  // A validator appends its description ("INT:INT in [1 - 10]"): the kind is the first word.
  type = type.substr(0, type.find_first_of(": "));
  if (type == "FLOAT") return "a number";
  if (type == "INT") return "a whole number";
  if (type == "UINT") return "a whole number of at least 0";
  if (type.empty() || type == "TEXT") return "a value";
  return "a value of the form " + type;
}

std::string valueName(const CLI::Option* opt) {
  const std::string type = opt ? opt->get_type_name() : std::string();
  return type.empty() ? "VALUE" : type;
}

/// A CLI11 sentence starts with a capital; ours continue after "apfm ...: ".
std::string lowerFirst(std::string s) {
  if (!s.empty()) s[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(s[0])));
  return s;
}

std::string describe(const CLI::App& app, const CLI::ParseError& error) {
  const std::string cmd = commandName(&app);
  const std::string what = error.what();
  if (dynamic_cast<const CLI::RequiredError*>(&error)) {
    if (what.rfind("A subcommand", 0) == 0 || what.rfind("Requires at least", 0) == 0) {
      return cmd + ": give a command: " + listOf(commandNames(app)) + " (" + cmd + " --help)";
    }
    const std::string name = leadingName(what, " is required");
    if (!name.empty()) {
      const CLI::Option* opt = nullptr;
      for (const CLI::Option* o : app.get_options()) {
        if (o->get_name() == name || o->check_name(name)) opt = o;
      }
      std::string line = cmd + ": " + name + " is required";
      if (opt && !opt->get_description().empty()) line += " (" + opt->get_description() + ")";
      return line;
    }
    return cmd + ": " + lowerFirst(what);
  }
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&error)) {
    // "--scan: 1 required TEXT missing": an option at the end of the line without its value.
    const std::string name = leadingName(what, ": ");
    if (!name.empty() && what.find(" missing") != std::string::npos) {
      const CLI::Option* opt = findOption(app, name);
      return cmd + ": " + name + " needs a value (" + name + " " + valueName(opt) + ")";
    }
    return cmd + ": " + lowerFirst(what);
  }
  if (dynamic_cast<const CLI::ConversionError*>(&error)) {
    // "Could not convert: --threshold = abc"
    const std::string prefix = "Could not convert: ";
    if (what.rfind(prefix, 0) == 0) {
      const std::string rest = what.substr(prefix.size());
      const std::size_t eq = rest.find(" = ");
      if (eq != std::string::npos) {
        const std::string name = rest.substr(0, eq);
        return cmd + ": " + name + ": '" + rest.substr(eq + 3) + "' is not " +
               whatTypeWants(findOption(app, name));
      }
    }
    return cmd + ": " + lowerFirst(what);
  }
  if (dynamic_cast<const CLI::ValidationError*>(&error)) {
    // "--count: Value 0 not in range 1 to 1000000"
    const std::string name = leadingName(what, ": ");
    if (name.empty()) return cmd + ": " + lowerFirst(what);
    std::string rest = what.substr(name.size() + 2);
    // CLI::Range checks before converting: "Value many not in range 1 to 10" is a wrong kind.
    const std::string value_prefix = "Value ", range = " not in range ";
    const std::size_t at = rest.find(range);
    if (rest.rfind(value_prefix, 0) == 0 && at != std::string::npos) {
      const std::string value = rest.substr(value_prefix.size(), at - value_prefix.size());
      char* end = nullptr;
      std::strtod(value.c_str(), &end);
      if (value.empty() || *end != '\0') {
        return cmd + ": " + name + ": '" + value + "' is not " +
               whatTypeWants(findOption(app, name)) + " (from " + rest.substr(at + range.size()) +
               ")";
      }
    }
    return cmd + ": " + name + ": " + lowerFirst(rest);
  }
  if (dynamic_cast<const CLI::ExcludesError*>(&error)) {
    const std::size_t at = what.find(" excludes ");
    if (at != std::string::npos) {
      return cmd + ": " + what.substr(0, at) + " and " + what.substr(at + 10) +
             " cannot be given together: give one of them";
    }
  }
  if (dynamic_cast<const CLI::RequiresError*>(&error)) {
    const std::size_t at = what.find(" requires ");
    if (at != std::string::npos) {
      return cmd + ": " + what.substr(0, at) + " needs " + what.substr(at + 10) + " as well";
    }
  }
  if (dynamic_cast<const CLI::ExtrasError*>(&error)) {
    const std::string prefix = "not expected: ";
    const std::size_t at = what.find(prefix);
    if (at != std::string::npos) {
      return cmd + ": unexpected argument '" + what.substr(at + prefix.size()) + "'";
    }
  }
  return cmd + ": " + lowerFirst(what);
}

}  // namespace

std::string usageErrorLine(const CLI::App& root, const std::vector<std::string>& args,
                           const CLI::ParseError& error) {
  const Walk w = walk(root, args);
  std::string line = w.fault.empty() ? describe(*w.command, error) : w.fault;
  // One line, whatever a description held.
  for (char& c : line) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  // "apfm fields: ..." reads as the command; the rule's form is "apfm: ...".
  if (line.rfind("apfm ", 0) == 0) {
    line = "apfm: " + line.substr(5);
  } else if (line.rfind("apfm: ", 0) != 0) {
    line = "apfm: " + line;
  }
  return line;
}

}  // namespace apfm::cli
