// Names of the ridge and umbilic classes, as written in reports.
#include <jetridge/ridges.hpp>

namespace jetridge {

const char* to_string(RidgeColor c) { return c == RidgeColor::blue ? "blue" : "red"; }

const char* to_string(RidgeType t) {
  switch (t) {
    case RidgeType::elliptic: return "elliptic";
    case RidgeType::hyperbolic: return "hyperbolic";
    default: return "mixed";
  }
}

const char* to_string(UmbilicKind k) {
  switch (k) {
    case UmbilicKind::lemon: return "lemon";
    case UmbilicKind::monstar: return "monstar";
    default: return "star";
  }
}

}  // namespace jetridge
