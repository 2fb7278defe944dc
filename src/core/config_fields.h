#pragma once
// One declaration per config key. A section lists its keys once, as an X-macro of lines
//   X(kind, name, arguments..., "what it means [unit]")
// and that list makes the struct's members (TANDEM_CONFIG_MEMBER), the reader's strict, range-checked reads
// (TANDEM_CONFIG_READ, expanded inside a reader with `m` the section's YamlMap and `c` the struct) and the key
// reference `tandem check --keys` prints (TANDEM_CONFIG_DOC). Kinds and their arguments:
//   number  (name, bound, doc)     double in `bound`           integer (name, bound, doc)  int in `bound`
//   flag    (name, doc)            bool                        text    (name, doc)          std::string
//   range   (name, bound, doc)     double[2], lo <= hi, both in `bound`
//   array   (name, n, bound, doc)  double[n], each in `bound`
//   choice  (name, Enum, names, doc)  an enum, spelt in the YAML as one of `names` (a ChoiceNames<Enum>)
//   number_at (name, "key", bound, doc), integer_at (the same, an int), flag_at (name, "key", doc): a member whose
//           YAML key is spelt otherwise
//           (the keys of a nested map kept in the parent struct: observation.noise.lin_vel is noise_lin_vel)
// A bound may use what the reader has in scope: an argument, or a key read before it (`c.N_C`). Checks across
// keys (order, fit, budgets) stay in the reader after the reads. Nested sections are plain members read by hand.
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"

namespace tandem {

/// The YAML spellings of an enum's values, in the order the error message lists them.
template <class Enum, std::size_t N>
using ChoiceNames = std::array<std::pair<Enum, const char*>, N>;

/// The YAML spelling of `value` in `names`; a value missing from its table is a programmer's bug and aborts.
template <class Enum, std::size_t N>
const char* choice_name(const ChoiceNames<Enum, N>& names, Enum value) {
  for (const auto& [v, name] : names)
    if (v == value) return name;
  panic("no YAML spelling for enum value " + std::to_string(static_cast<int>(value)));
}

/// The value `names` spells as `spelt`; nullopt for any other spelling.
template <class Enum, std::size_t N>
std::optional<Enum> choice_value(const ChoiceNames<Enum, N>& names, const std::string& spelt) {
  for (const auto& [value, name] : names)
    if (spelt == name) return value;
  return std::nullopt;
}

/// The YAML spellings of `names`, "a | b | c".
template <class Enum, std::size_t N>
std::string choice_list(const ChoiceNames<Enum, N>& names) {
  std::string s;
  for (const auto& [value, name] : names) s += (s.empty() ? "" : " | ") + std::string(name);
  return s;
}

/// One key of a section, as `tandem check --keys` lists it.
struct ConfigKeyDoc {
  std::string kind;
  std::string name;
  std::string bound;  ///< the bound's C++ expression, the choices of a choice, "" for a flag or text
  std::string doc;
};

/// Appends a nested section's keys to `keys`, each name prefixed with `prefix` ("route.").
inline void append_keys(std::vector<ConfigKeyDoc>& keys, const std::string& prefix,
                        const std::vector<ConfigKeyDoc>& nested) {
  for (ConfigKeyDoc d : nested) {
    d.name = prefix + d.name;
    keys.push_back(std::move(d));
  }
}

}  // namespace tandem

#define TANDEM_CONFIG_MEMBER(kind, ...) TANDEM_CONFIG_MEMBER_##kind(__VA_ARGS__)
#define TANDEM_CONFIG_MEMBER_number(name, bound, doc) double name;
#define TANDEM_CONFIG_MEMBER_integer(name, bound, doc) int name;
#define TANDEM_CONFIG_MEMBER_flag(name, doc) bool name;
#define TANDEM_CONFIG_MEMBER_text(name, doc) std::string name;
#define TANDEM_CONFIG_MEMBER_range(name, bound, doc) double name[2];
#define TANDEM_CONFIG_MEMBER_array(name, n, bound, doc) double name[n];
#define TANDEM_CONFIG_MEMBER_choice(name, Enum, names, doc) Enum name;
#define TANDEM_CONFIG_MEMBER_number_at(name, key, bound, doc) double name;
#define TANDEM_CONFIG_MEMBER_integer_at(name, key, bound, doc) int name;
#define TANDEM_CONFIG_MEMBER_flag_at(name, key, doc) bool name;

#define TANDEM_CONFIG_READ(kind, ...) TANDEM_CONFIG_READ_##kind(__VA_ARGS__)
#define TANDEM_CONFIG_READ_number(name, bound, doc) c.name = m.number(#name, bound);
#define TANDEM_CONFIG_READ_integer(name, bound, doc) c.name = m.integer(#name, bound);
#define TANDEM_CONFIG_READ_flag(name, doc) c.name = m.boolean(#name);
#define TANDEM_CONFIG_READ_text(name, doc) c.name = m.text(#name);
#define TANDEM_CONFIG_READ_range(name, bound, doc) read_range(m, #name, c.name, bound);
#define TANDEM_CONFIG_READ_array(name, n, bound, doc) read_array(m, #name, c.name, bound);
#define TANDEM_CONFIG_READ_choice(name, Enum, names, doc) c.name = read_choice(m, #name, names);
#define TANDEM_CONFIG_READ_number_at(name, key, bound, doc) c.name = m.number(key, bound);
#define TANDEM_CONFIG_READ_integer_at(name, key, bound, doc) c.name = m.integer(key, bound);
#define TANDEM_CONFIG_READ_flag_at(name, key, doc) c.name = m.boolean(key);

#define TANDEM_CONFIG_DOC(kind, ...) TANDEM_CONFIG_DOC_##kind(__VA_ARGS__)
#define TANDEM_CONFIG_DOC_number(name, bound, doc) {"number", #name, #bound, doc},
#define TANDEM_CONFIG_DOC_integer(name, bound, doc) {"integer", #name, #bound, doc},
#define TANDEM_CONFIG_DOC_flag(name, doc) {"flag", #name, "", doc},
#define TANDEM_CONFIG_DOC_text(name, doc) {"text", #name, "", doc},
#define TANDEM_CONFIG_DOC_range(name, bound, doc) {"range", #name, #bound, doc},
#define TANDEM_CONFIG_DOC_array(name, n, bound, doc) {"array of " #n, #name, #bound, doc},
#define TANDEM_CONFIG_DOC_choice(name, Enum, names, doc) {"choice", #name, choice_list(names), doc},
#define TANDEM_CONFIG_DOC_number_at(name, key, bound, doc) {"number", key, #bound, doc},
#define TANDEM_CONFIG_DOC_integer_at(name, key, bound, doc) {"integer", key, #bound, doc},
#define TANDEM_CONFIG_DOC_flag_at(name, key, doc) {"flag", key, "", doc},
