// certmesh/bezier/certainty.hpp — the three-valued answer of certified tests.
//
// Holds and Fails are proven exactly (a certificate, or an exact counterexample);
// Undecided means a subdivision depth limit was reached first: callers treat it as
// "not certified" (the conservative side), never as Holds.
#pragma once

namespace certmesh {

enum class Certainty { Holds, Fails, Undecided };

inline const char* to_string(Certainty c) {
  switch (c) {
    case Certainty::Holds: return "holds";
    case Certainty::Fails: return "fails";
    case Certainty::Undecided: return "undecided";
  }
  return "?";
}

}  // namespace certmesh
