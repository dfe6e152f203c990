// Command-line messages: a check of the words on the command line before CLI11 parses them,
// and the translation of the CLI11 errors that remain, so that every error a user can
// trigger names the subcommand or flag, says what was expected and, for a misspelt name,
// offers the closest valid one.
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "common.hpp"
#include "wheelleg/errors.hpp"

namespace wheelleg::cli {

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string strip_dashes(const std::string& s) { return s.substr(std::min(s.find_first_not_of('-'), s.size())); }

bool is_number(const std::string& s) {
  if (s.empty()) return false;
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return end && *end == '\0';
}

std::string app_label(const CLI::App* app) {
  std::string label;
  for (const CLI::App* a = app; a && a->get_parent(); a = a->get_parent())
    label = a->get_name() + (label.empty() ? "" : " ") + label;
  return label;  // "" for the top level, "rim", "export outline"
}

/// "rim: " before a message about subcommand `rim`, "" at the top level (main adds "wheelleg: ").
std::string prefix(const std::string& label) { return label.empty() ? "" : label + ": "; }
/// The help command for `label`: "wheelleg rim --help".
std::string help_of(const std::string& label) {
  return "`wheelleg " + (label.empty() ? std::string() : label + " ") + "--help`";
}

std::vector<std::string> subcommand_names(const CLI::App* app) {
  std::vector<std::string> names;
  for (const CLI::App* s : app->get_subcommands([](const CLI::App*) { return true; })) names.push_back(s->get_name());
  return names;
}

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

/// Every spelling of an option ("--tread", "-o", "--output").
std::vector<std::string> spellings(const CLI::Option* o) {
  std::vector<std::string> s;
  for (const auto& n : o->get_lnames()) s.push_back("--" + n);
  for (const auto& n : o->get_snames()) s.push_back("-" + n);
  return s;
}

const CLI::Option* find_option(const CLI::App* app, const std::string& name) {
  for (const CLI::Option* o : app->get_options()) {
    for (const auto& s : spellings(o))
      if (s == name) return o;
  }
  return nullptr;
}

std::string first_spelling(const CLI::Option* o) {
  auto s = spellings(o);
  return s.empty() ? o->get_name() : s.front();
}

/// What an option expects, for "missing value" messages: its description.
std::string expected_of(const CLI::Option* o) {
  std::string d = o->get_description();
  return d.empty() ? "a value" : d;
}

}  // namespace

std::string closest_name(const std::string& given, const std::vector<std::string>& candidates) {
  const std::string g = strip_dashes(given);
  if (g.empty()) return "";
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const auto& c : candidates) {
    const std::string cs = strip_dashes(c);
    // A prefix ("-v" for "--version", "--tr" for "--tread") counts as close.
    std::size_t d = cs.compare(0, g.size(), g) == 0 ? 0 : edit_distance(g, cs);
    if (d < best_d) best_d = d, best = c;
  }
  const std::size_t allowed = std::max<std::size_t>(2, g.size() / 3);
  return best_d <= allowed ? best : "";
}

void check_command_line(const CLI::App& app, int argc, char** argv) {
  const CLI::App* cur = &app;
  std::map<const CLI::Option*, std::string> seen;  // option -> first value
  std::size_t positionals_used = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string tok = argv[i];
    if (tok == "--") return;  // the rest is positional; CLI11 checks it
    const bool looks_like_option = tok.size() > 1 && tok[0] == '-' && !is_number(tok);
    if (!looks_like_option) {
      // A subcommand of the current command, a positional, or an unexpected word.
      const auto subs = subcommand_names(cur);
      if (std::find(subs.begin(), subs.end(), tok) != subs.end()) {
        cur = cur->get_subcommand(tok);
        seen.clear();
        positionals_used = 0;
        continue;
      }
      std::size_t positionals = 0;
      for (const CLI::Option* o : cur->get_options())
        if (!o->nonpositional()) positionals += static_cast<std::size_t>(std::max(1, o->get_items_expected_max()));
      if (positionals_used < positionals) {
        ++positionals_used;
        continue;
      }
      const std::string label = app_label(cur);
      if (!subs.empty()) {
        const std::string near = closest_name(tok, subs);
        throw InputError(prefix(label) + "unknown subcommand \"" + tok + "\"" +
                         (near.empty() ? "" : "; did you mean \"" + near + "\"?") + " (subcommands: " + joined(subs) +
                         ")");
      }
      throw InputError(prefix(label) + "unexpected argument \"" + tok + "\" (options take the form --name VALUE; " +
                       help_of(label) + " lists them)");
    }
    // An option: --name, --name=VALUE, -x, -xVALUE.
    std::string name = tok, inline_value;
    bool has_inline = false;
    if (tok.rfind("--", 0) == 0) {
      if (auto eq = tok.find('='); eq != std::string::npos) {
        name = tok.substr(0, eq);
        inline_value = tok.substr(eq + 1);
        has_inline = true;
      }
    } else if (tok.size() > 2) {
      name = tok.substr(0, 2);
      inline_value = tok.substr(2);
      has_inline = true;
    }
    const CLI::Option* opt = find_option(cur, name);
    if (!opt) {
      std::vector<std::string> names;
      for (const CLI::Option* o : cur->get_options())
        for (const auto& s : spellings(o)) names.push_back(s);
      const std::string near = closest_name(name, names);
      const std::string label = app_label(cur);
      std::string msg = prefix(label) + "unknown option " + name;
      if (!near.empty()) msg += "; did you mean " + near + "?";
      if (cur == &app)
        msg += " (options go after the subcommand: `wheelleg SUBCOMMAND --help` lists them)";
      else
        msg += " (" + help_of(label) + " lists the options)";
      throw InputError(msg);
    }
    if (opt->get_expected_max() == 0) continue;  // a flag (--json, --help, --version)
    std::string value;
    if (has_inline) {
      if (inline_value.empty())
        throw InputError(name + ": empty value after '=' (write " + name + "=VALUE or " + name +
                         " VALUE; expected " + expected_of(opt) + ")");
      value = inline_value;
    } else {
      const bool next_is_value = i + 1 < argc && !(argv[i + 1][0] == '-' && argv[i + 1][1] != '\0' && !is_number(argv[i + 1]));
      if (!next_is_value) throw InputError(name + ": missing value; expected " + expected_of(opt));
      value = argv[++i];
    }
    if (value.empty()) throw InputError(name + ": empty value; expected " + expected_of(opt));
    if (std::isspace(static_cast<unsigned char>(value.front())) || std::isspace(static_cast<unsigned char>(value.back())))
      throw InputError(name + ": \"" + value + "\" has a leading or trailing space; expected " + expected_of(opt));
    if (auto it = seen.find(opt); it != seen.end() && opt->get_expected_max() <= 1)
      throw InputError(first_spelling(opt) + ": given twice (" + it->second + ", then " + value + "); give it once");
    seen.emplace(opt, value);
  }
}

std::string explain_parse_error(const CLI::App& app, const CLI::ParseError& e) {
  const std::string what = e.what();
  // The deepest subcommand that was selected: its options and subcommands are the context.
  const CLI::App* cur = &app;
  for (;;) {
    auto parsed = cur->get_subcommands();
    if (parsed.empty()) break;
    cur = parsed.front();
  }
  const std::string label = app_label(cur);
  if (dynamic_cast<const CLI::RequiredError*>(&e)) {
    if (what.find("subcommand") != std::string::npos || what.find("A subcommand") != std::string::npos)
      return prefix(label) + "a subcommand is required (one of " + joined(subcommand_names(cur)) + "; " +
             help_of(label) + " describes them)";
    // "--tread is required"
    const std::string name = what.substr(0, what.find(' '));
    if (const CLI::Option* o = find_option(cur, name)) return name + ": required; expected " + expected_of(o);
    if (name.rfind("--", 0) != 0) {
      for (const CLI::Option* o : cur->get_options())
        if (!o->nonpositional() && o->get_name() == name)
          return prefix(label) + "missing " + name + " (" + expected_of(o) + ")";
    }
    return prefix(label) + what;
  }
  if (dynamic_cast<const CLI::ConversionError*>(&e)) {
    // "Could not convert: --steps = abc"
    const std::string head = "Could not convert: ";
    if (what.rfind(head, 0) == 0) {
      const std::string rest = what.substr(head.size());
      const auto eq = rest.find(" = ");
      const std::string name = rest.substr(0, eq);
      const std::string value = eq == std::string::npos ? "" : rest.substr(eq + 3);
      const CLI::Option* o = find_option(cur, name);
      const std::string type = o ? o->get_type_name() : "";
      return name + ": expected " + (type == "INT" || type == "UINT" ? "a whole number" : "a number") +
             (o ? " (" + expected_of(o) + ")" : "") + ", got \"" + value + "\"";
    }
    return prefix(label) + what;
  }
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&e)) {
    const std::string name = what.substr(0, what.find(':'));
    if (const CLI::Option* o = find_option(cur, name)) {
      if (what.find("At Most") != std::string::npos) return name + ": given more than once; give it once";
      return name + ": wrong number of values; expected " + expected_of(o);
    }
    return prefix(label) + what;
  }
  if (dynamic_cast<const CLI::ExtrasError*>(&e)) return prefix(label) + what + " (" + help_of(label) + " lists the options)";
  // A validator's message already starts with the flag ("--tread: expected ...").
  return what.rfind('-', 0) == 0 ? what : prefix(label) + what;
}

}  // namespace wheelleg::cli
