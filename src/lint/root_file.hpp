#pragma once
// The file a program was loaded from (its imports come first), and whether it states goals.
#include "elab/loader.hpp"
#include "elab/model.hpp"

namespace iinv::lint {

inline diag::FileId root_file(const elab::LoadedProgram& loaded) { return loaded.files.back()->file; }

// A file with claims or designs is a spec; one without is a library of names for others to use.
inline bool states_goals(const elab::Model& model, diag::FileId file) {
  for (const elab::Claim& c : model.claims) {
    if (c.span.file == file) return true;
  }
  for (const elab::SimulationClaim& c : model.simulation_claims) {
    if (c.span.file == file) return true;
  }
  for (const elab::Design& d : model.designs) {
    if (d.span.file == file) return true;
  }
  return false;
}

}  // namespace iinv::lint
