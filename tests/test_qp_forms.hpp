// The KKT forms every solver test runs (docs/qp_solver.md): the full
// quasi-definite system, the condensed one (every row of G eliminated) and a
// partly condensed one (rows of at most 4 entries eliminated, the rest kept).
#pragma once
#include <string>
#include <vector>
#include "qp/qp_emitter.hpp"
#include "qp/scp_like_qp.hpp"

struct NamedKktForm {
  std::string name;
  trajgen::EmitOptions options;
};

inline std::vector<NamedKktForm> kkt_forms(const trajgen::EmitOptions& base = {}) {
  std::vector<NamedKktForm> forms(3, NamedKktForm{"", base});
  forms[0].name = "full";
  forms[0].options.kkt_form = trajgen::KktForm::full;
  forms[1].name = "condensed";
  forms[1].options.kkt_form = trajgen::KktForm::condensed;
  forms[2].name = "condensed<=4";
  forms[2].options.kkt_form = trajgen::KktForm::condensed;
  forms[2].options.condense_max_row_nnz = 4;
  return forms;
}

// A small SCP-shaped family with equality rows (shared by the random-QP and
// start tests).
inline trajgen::ScpLikeSize small_scp_size_with_equalities() {
  trajgen::ScpLikeSize size;
  size.points = 12;
  size.obstacles = 8;
  size.coupling_rows = 60;
  size.slacks = 36;
  size.bound_rows = 40;
  size.equalities = 10;
  return size;
}
