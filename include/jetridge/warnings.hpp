// Every warning jetridge can give, by id. A warning is a string "ID: text" (in the run summary on
// stderr and in the JSON reports' "warnings"); docs/warnings.md explains each id: what it means
// for the result and what the user can do. `warning("id", text)` refuses an unknown id at compile
// time, so the table below is the complete list (a test checks it against the document).
// Header-only and dependency-free: every layer may include it.
#pragma once

#include <string>
#include <string_view>

namespace jetridge {

struct WarningKind {
  std::string_view id;
  std::string_view source;  // what gives it
};

inline constexpr WarningKind warning_kinds[] = {
    {"fit-failed", "fit"},
    {"degree-lowered", "fit"},
    {"ill-conditioned", "fit"},
    {"unoriented-normals", "fit"},
    {"noise-at-largest-radius", "fit"},
    {"neighbourhood-below-noise", "fit"},
    {"umbilic-everywhere", "ridges"},
    {"umbilic-region", "ridges"},
    {"poincare-hopf", "ridges"},
    {"odd-crossings", "ridges"},
    {"singular-parametrization", "polysurf"},
    {"umbilics-not-overlaid", "polysurf plot"},
    {"graph-degree", "polysurf topology"},
};

// A registered warning id; a string literal converts to it only if it is in warning_kinds.
struct WarningId {
  std::string_view id;
  consteval WarningId(const char* text) : id(text) {  // NOLINT: implicit on purpose
    bool known = false;
    for (const WarningKind& k : warning_kinds) known |= k.id == id;
    if (!known) throw "unknown warning id: add it to warning_kinds and to docs/warnings.md";
  }
};

// "ID: text".
inline std::string warning(WarningId id, std::string_view text) {
  std::string w(id.id);
  w += ": ";
  w += text;
  return w;
}

// The id of a warning ("" when it has none).
inline std::string_view warning_id(std::string_view w) {
  const auto colon = w.find(": ");
  if (colon == std::string_view::npos) return {};
  const std::string_view id = w.substr(0, colon);
  for (const WarningKind& k : warning_kinds)
    if (k.id == id) return id;
  return {};
}

}  // namespace jetridge
