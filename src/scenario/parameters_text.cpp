// SPDX-License-Identifier: GPL-3.0-or-later
/// Key paths, "did you mean", type and unit checks, message wording for scenario parameters.
#include "scenario/parameters_text.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.hpp"

namespace brisance::scenario::detail {

/// "parent.key", or "key" at the root.
std::string join(std::string_view parent, std::string_view key) {
  return parent.empty() ? std::string(key) : fmt::format("{}.{}", parent, key);
}

/// Edit distance (insertions, deletions, substitutions) between two words.
std::size_t levenshtein(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) {
    row[j] = j;
  }
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0U : 1U)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

/// The closest candidate within max(2, length/3) edits of `word`, or nullptr.
const std::string* closest(std::string_view word, const std::vector<std::string>& candidates) {
  const std::string* best = nullptr;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& candidate : candidates) {
    if (const std::size_t distance = levenshtein(word, candidate); distance < best_distance) {
      best = &candidate;
      best_distance = distance;
    }
  }
  return best;
}

/// "a, b, c".
std::string comma_list(const std::vector<std::string>& words) { return fmt::format("{}", fmt::join(words, ", ")); }

/// Whether some declared path starts with `prefix` (or, with `exact`, equals it).
bool declared_below(const ParameterSchema& schema, const std::string& prefix, bool exact) {
  const auto& all = schema.declarations();
  return std::any_of(all.begin(), all.end(),
                     [&](const ParameterDeclaration& d) { return d.path.starts_with(prefix) && (!exact || d.path == prefix); });
}

/// Generic path "x" is a table: some declared key lies below "x.".
bool is_table(const ParameterSchema& schema, std::string_view generic) {
  return declared_below(schema, fmt::format("{}.", generic));
}

/// Generic path "x" is an array of tables: some declared key lies below "x[].".
bool is_table_array(const ParameterSchema& schema, std::string_view generic) {
  return declared_below(schema, fmt::format("{}[].", generic));
}

/// Generic path of a child key: "parent.key" when declared, else "parent.*" when that is declared.
std::string child_generic(const ParameterSchema& schema, std::string_view parent, std::string_view key) {
  const auto declares = [&](const std::string& name) {
    return declared_below(schema, name, true) || is_table(schema, name) || is_table_array(schema, name);
  };
  const std::string candidate = join(parent, key);
  const std::string wildcard = join(parent, "*");
  return (!declares(candidate) && declares(wildcard)) ? wildcard : candidate;
}

/// Declared child names of a generic table path (without "*"), in declaration order.
std::vector<std::string> child_names(const ParameterSchema& schema, std::string_view parent) {
  const std::string prefix = parent.empty() ? std::string() : fmt::format("{}.", parent);
  std::vector<std::string> names;
  for (const auto& declaration : schema.declarations()) {
    if (!declaration.path.starts_with(prefix)) {
      continue;
    }
    const std::string_view rest = std::string_view(declaration.path).substr(prefix.size());
    std::string name(rest.substr(0, rest.find_first_of(".[")));
    if (name != "*" && std::find(names.begin(), names.end(), name) == names.end()) {
      names.push_back(std::move(name));
    }
  }
  return names;
}

/// "unknown key 'rock.x'; did you mean 'rock.y'?" or "...; valid keys of [rock]: a, b".
std::string unknown_message(const ParameterSchema& schema, std::string_view parent, std::string_view generic_parent,
                            std::string_view key, bool table) {
  const std::vector<std::string> names = child_names(schema, generic_parent);
  std::string message = fmt::format("unknown {} '{}'", table ? "table" : "key", join(parent, key));
  if (const std::string* near = closest(key, names); near != nullptr) {
    return message + fmt::format("; did you mean '{}'?", join(parent, *near));
  }
  const std::string owner = parent.empty() ? std::string("the top level") : fmt::format("[{}]", parent);
  return message + fmt::format("; valid names in {}: {}", owner, comma_list(names));
}

/// "an angle in degrees or a string such as \"40 deg\"" and the like, for messages.
std::string number_expectation(Dimension dimension) {
  if (dimension == Dimension::dimensionless) {
    return "a number";
  }
  const std::string_view name = dimension_name(dimension);
  const std::string unit = dimension == Dimension::angle ? std::string("degrees") : std::string(si_unit(dimension));
  return fmt::format("{} {} in {} or a string such as \"{}\"", name.find_first_of("aeiou") == 0 ? "an" : "a", name, unit,
                     quantity_example(dimension));
}

/// What a declaration expects, for messages: "expected a pressure in Pa or a string such as ...".
std::string expectation(const ParameterDeclaration& declaration) {
  switch (declaration.kind) {
    case ValueKind::number: return "expected " + number_expectation(declaration.dimension);
    case ValueKind::integer: return "expected an integer";
    case ValueKind::boolean: return "expected true or false";
    case ValueKind::number_array: return "expected a number or an array, each entry " + number_expectation(declaration.dimension);
    case ValueKind::point_array:
      return "expected an array of [x, y] pairs, each coordinate " + number_expectation(declaration.dimension);
    case ValueKind::string_array:
      return declaration.choices.empty() ? std::string("expected an array of strings")
                                         : "expected an array of strings, each one of: " + comma_list(declaration.choices);
    case ValueKind::string:
      return declaration.choices.empty() ? std::string("expected a string")
                                         : "expected one of: " + comma_list(declaration.choices);
  }
  return "expected a value";
}

/// "a boolean", "a string \"x\"", "an array" ... for messages.
std::string describe(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string: return fmt::format("the string \"{}\"", node.as_string()->get());
    case toml::node_type::integer: return fmt::format("the integer {}", node.as_integer()->get());
    case toml::node_type::floating_point: return fmt::format("the number {}", node.as_floating_point()->get());
    case toml::node_type::boolean: return node.as_boolean()->get() ? "true" : "false";
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    default: return "a date or time";
  }
}

/// SI value of a number or unit string; sets `why` when it is neither or not finite.
std::optional<double> to_si(const toml::node& node, Dimension dimension, std::string& why) {
  if (const auto* text = node.as_string(); text != nullptr) {
    return parse_quantity(text->get(), dimension, why);
  }
  const auto* integer = node.as_integer();
  const auto* floating = node.as_floating_point();
  const double value =
      integer != nullptr ? static_cast<double>(integer->get()) : (floating != nullptr ? floating->get() : std::nan(""));
  if (!std::isfinite(value)) {
    why = fmt::format("expected {}; got {}", number_expectation(dimension), describe(node));
    return std::nullopt;
  }
  return plain_number_to_si(value, dimension);
}

/// Why a value does not fit its declaration, or "" when it fits.
std::string check_value(const toml::node& node, const ParameterDeclaration& declaration) {
  std::string why;
  switch (declaration.kind) {
    case ValueKind::number: to_si(node, declaration.dimension, why); return why;
    case ValueKind::integer: return node.is_integer() ? "" : expectation(declaration) + "; got " + describe(node);
    case ValueKind::boolean: return node.is_boolean() ? "" : expectation(declaration) + "; got " + describe(node);
    case ValueKind::string: {
      const auto* text = node.as_string();
      const auto& choices = declaration.choices;
      if (text == nullptr) {
        return expectation(declaration) + "; got " + describe(node);
      }
      if (choices.empty() || std::find(choices.begin(), choices.end(), text->get()) != choices.end()) {
        return "";
      }
      const std::string* near = closest(text->get(), choices);
      return fmt::format("\"{}\" is not valid; {}{}", text->get(), expectation(declaration),
                         near != nullptr ? fmt::format(" (did you mean \"{}\"?)", *near) : std::string());
    }
    case ValueKind::number_array: {
      const auto* array = node.as_array();
      if (array == nullptr) {
        // A single number stands for a one-entry array (e.g. a step pressure's `value`).
        if (to_si(node, declaration.dimension, why)) return "";
        return expectation(declaration) + "; got " + describe(node);
      }
      for (std::size_t i = 0; i < array->size(); ++i) {
        if (!to_si(*array->get(i), declaration.dimension, why)) {
          return fmt::format("entry {}: {}", i, why);
        }
      }
      return "";
    }
    case ValueKind::point_array: {
      const auto* array = node.as_array();
      if (array == nullptr) {
        return expectation(declaration) + "; got " + describe(node);
      }
      for (std::size_t i = 0; i < array->size(); ++i) {
        const auto* pair = array->get(i)->as_array();
        if (pair == nullptr || pair->size() != 2) {
          return fmt::format("entry {}: expected an [x, y] pair; got {}", i,
                             pair == nullptr ? describe(*array->get(i)) : fmt::format("an array of {} values", pair->size()));
        }
        for (std::size_t k = 0; k < 2; ++k) {
          if (!to_si(*pair->get(k), declaration.dimension, why)) {
            return fmt::format("entry {}: {}", i, why);
          }
        }
      }
      return "";
    }
    case ValueKind::string_array: {
      const auto* array = node.as_array();
      if (array == nullptr) {
        return expectation(declaration) + "; got " + describe(node);
      }
      const auto& choices = declaration.choices;
      for (std::size_t i = 0; i < array->size(); ++i) {
        const auto* text = array->get(i)->as_string();
        if (text == nullptr) {
          return fmt::format("entry {}: expected a string; got {}", i, describe(*array->get(i)));
        }
        if (!choices.empty() && std::find(choices.begin(), choices.end(), text->get()) == choices.end()) {
          const std::string* near = closest(text->get(), choices);
          return fmt::format("entry {}: \"{}\" is not valid; expected one of: {}{}", i, text->get(), comma_list(choices),
                             near != nullptr ? fmt::format(" (did you mean \"{}\"?)", *near) : std::string());
        }
      }
      return "";
    }
  }
  return "";
}

/// The value "v" of the TOML text "v = <text>", or nullopt when that is not TOML.
std::optional<toml::table> parse_toml_value(std::string_view text) {
  try {
    toml::table table = toml::parse(fmt::format("v = {}\n", text));
    if (table.size() == 1 && table.contains("v")) {
      return table;
    }
  } catch (const toml::parse_error&) {}
  return std::nullopt;
}

/// "hole[0].delay" and "hole.0.delay" -> {"hole", "0", "delay"}.
std::vector<std::string> split_key_path(std::string_view text) {
  std::vector<std::string> parts;
  std::string part;
  for (const char c : text) {
    if (c == '.' || c == '[' || c == ']') {
      if (!part.empty()) {
        parts.push_back(std::move(part));
      }
      part.clear();
    } else if (c != ' ') {
      part += c;
    }
  }
  if (!part.empty()) {
    parts.push_back(std::move(part));
  }
  return parts;
}

/// The default of a declaration as the node "v" of a table, or nullopt when it has none or it is not valid.
/// Number and string defaults are plain text ("60 GPa", "free"), parsed like written strings; others are TOML.
std::optional<toml::table> default_node(const ParameterDeclaration& declaration) {
  if (!declaration.default_value) {
    return std::nullopt;
  }
  std::optional<toml::table> holder;
  if (declaration.kind == ValueKind::number || declaration.kind == ValueKind::string) {
    holder.emplace().insert_or_assign("v", *declaration.default_value);
  } else {
    holder = parse_toml_value(*declaration.default_value);
  }
  return (holder && check_value(*holder->get("v"), declaration).empty()) ? holder : std::nullopt;
}

/// "number", "integer", "string", "boolean", "number[]".
std::string_view kind_name(ValueKind kind) {
  static constexpr std::array<std::string_view, 7> names{"number",   "integer", "string",  "boolean",
                                                         "number[]", "point[]", "string[]"};
  return names[static_cast<std::size_t>(kind)];
}

/// "(length, m)", "(angle, deg)", "(string)" for missing-key messages.
std::string kind_note(const ParameterDeclaration& declaration) {
  const bool numeric = declaration.kind == ValueKind::number || declaration.kind == ValueKind::number_array ||
                       declaration.kind == ValueKind::point_array;
  if (!numeric || declaration.dimension == Dimension::dimensionless) {
    return fmt::format("({})", kind_name(declaration.kind));
  }
  const std::string_view unit = declaration.dimension == Dimension::angle ? "deg" : si_unit(declaration.dimension);
  return fmt::format("({}, {})", dimension_name(declaration.dimension), unit);
}

}  // namespace brisance::scenario::detail
