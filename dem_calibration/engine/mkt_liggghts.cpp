/*---------------------------------------------------------------------------*\
    mkt: the Chialvo & Sundaresan (2013) modified kinetic theory
-------------------------------------------------------------------------------
    Copyright (C) 2026 mkt contributors
    Uses the library API of LIGGGHTS 3.8.0 (GPL-2.0-or-later; DCS Computing
    GmbH, and LAMMPS, Sandia Corporation).
-------------------------------------------------------------------------------
License
    This file is part of mkt.

    mkt is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

    mkt is distributed in the hope that it will be useful, but WITHOUT
    ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or
    FITNESS FOR A PARTICULAR PURPOSE.  See the GNU General Public License
    for more details.

    You should have received a copy of the GNU General Public License
    along with mkt.  If not, see <http://www.gnu.org/licenses/>.
\*---------------------------------------------------------------------------*/

// mkt-liggghts: LIGGGHTS 3.8.0 (Debian build) driver with the cure for the
// triclinic-box bug.
//
// Debian's LIGGGHTS 3.8.0 Domain constructor leaves prd_lamda and prd_half_lamda
// at 0 instead of (1,1,1) and (0.5,0.5,0.5).  With a triclinic box (needed for
// Lees-Edwards shear via `fix deform xz erate ... remap v`) no ghost atoms are made
// across periodic faces, atoms are lost and parallel runs hang.  Both members are
// public: this program creates the LIGGGHTS instance through the library API,
// sets them to their correct values, and then runs the input script exactly as
// the stock `liggghts` executable would (same command-line options: -in, -var,
// -log, -screen, -echo, ...).
//
// Second repair, fix style `mkt/vremap_flip` (use it, defined BEFORE `fix deform`,
// whenever `fix deform ... remap v` tilts a box that may flip):
// when the tilt passes half a box length, FixDeform::pre_exchange() flips the box and
// calls Domain::remap(x, image) for every atom.  Between re-neighbourings atoms may
// sit outside the box; remap() wraps such an atom across the z face WITHOUT the
// velocity shift (gammadot*Lz in x) that Domain::pbc() applies with remap v.  That
// atom then moves at the wrong streaming velocity: the peculiar momentum jumps by
// m*gammadot*Lz and a burst of energy is injected (seen here with N = 300: once
// every few flips).  The fix calls Domain::pbc() (which does shift the velocities)
// in pre_exchange, i.e. on re-neighbouring steps just before the flip, so that
// the flip finds every atom inside the box in z and only wraps in x (which needs
// no velocity change).  The same call is made by Verlet right after pre_exchange,
// so on steps without a flip it changes nothing.  (Debian's LAMMPS 29 Sep 2021 has
// the same flaw; upstream LAMMPS is adding velocity-aware remapping,
// domain->remap(x, image, v), e.g. lammps/lammps PR #4577.)
//
// Limitation: the `clear` input command re-creates the Domain (and so undoes the
// cure); scripts run with this driver must not use `clear`.
//
// Extra options (anywhere on the command line; handled here, not passed to LIGGGHTS):
//   --mkt-version      print the driver and LIGGGHTS versions and exit
//   --mkt-no-cure      do NOT apply the cure (to demonstrate the bug in tests)
#include <mpi.h>

#include <csignal>
#include <map>
#include <string>
#include <cstdio>
#include <cstring>
#include <vector>

#include "atom.h"
#include "domain.h"
#include "fix.h"
#include "input.h"
#include "lammps.h"
#include "signal_handling.h"
#include "universe.h"
// Modify keeps its fix-style table private; the only way to register a style from
// outside the library.  Access control does not change the class layout.
#define private public
#include "modify.h"
#undef private

#ifndef MKT_LIGGGHTS_DRIVER_VERSION
#define MKT_LIGGGHTS_DRIVER_VERSION "1.0"
#endif

using namespace LAMMPS_NS;

namespace {

void install_signal_handlers() {
  // As LIGGGHTS' own main(): SIGINT/SIGTERM request a clean stop at the end of
  // the current time step; SIGUSR1 requests a restart file.
  struct sigaction int_action, usr1_action;
  std::memset(&int_action, 0, sizeof(int_action));
  std::memset(&usr1_action, 0, sizeof(usr1_action));
  int_action.sa_handler = SignalHandler::int_handler;
  sigaction(SIGINT, &int_action, nullptr);
  sigaction(SIGTERM, &int_action, nullptr);
  usr1_action.sa_handler = SignalHandler::usr1_handler;
  sigaction(SIGUSR1, &usr1_action, nullptr);
}

class FixMktVremapFlip : public Fix {
 public:
  FixMktVremapFlip(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
    if (narg != 3) error->all(FLERR, "Illegal fix mkt/vremap_flip command (no arguments)");
  }
  int setmask() override { return FixConst::PRE_EXCHANGE; }
  void init() override {
    // must precede fix deform in the fix list (fixes are called in definition order)
    for (int i = 0; i < modify->nfix; ++i) {
      if (std::strcmp(modify->fix[i]->style, "deform") == 0) {
        if (i < modify->find_fix(id))
          error->all(FLERR, "fix mkt/vremap_flip must be defined before fix deform");
        break;
      }
    }
  }
  void pre_exchange() override {
    if (domain->triclinic) domain->x2lamda(atom->nlocal);
    domain->pbc();
    if (domain->triclinic) domain->lamda2x(atom->nlocal);
  }
};

Fix* create_vremap_flip(LAMMPS* lmp, int narg, char** arg) {
  return new FixMktVremapFlip(lmp, narg, arg);
}

void register_styles(LAMMPS* lmp) {
  (*lmp->modify->fix_map)["mkt/vremap_flip"] = &create_vremap_flip;
}

// The cure: the values upstream LIGGGHTS sets in Domain::Domain().
void apply_triclinic_cure(Domain* domain) {
  for (int k = 0; k < 3; ++k) {
    domain->prd_lamda[k] = 1.0;
    domain->prd_half_lamda[k] = 0.5;
  }
}

}  // namespace

int main(int argc, char** argv) {
  bool cure = true;
  bool version_only = false;
  std::vector<char*> args;
  args.push_back(argv[0]);
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--mkt-no-cure") == 0) {
      cure = false;
    } else if (std::strcmp(argv[i], "--mkt-version") == 0) {
      version_only = true;
    } else {
      args.push_back(argv[i]);
    }
  }
  int nargs = static_cast<int>(args.size());
  args.push_back(nullptr);

  install_signal_handlers();
  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);

  if (version_only) {
    char* vargs[] = {argv[0], const_cast<char*>("-log"), const_cast<char*>("none"),
                     const_cast<char*>("-screen"), const_cast<char*>("none"), nullptr};
    LAMMPS* lmp = new LAMMPS(5, vargs, MPI_COMM_WORLD);
    if (rank == 0)
      std::printf("mkt-liggghts %s (LIGGGHTS %s, triclinic cure)\n",
                  MKT_LIGGGHTS_DRIVER_VERSION, lmp->universe->version);
    delete lmp;
    MPI_Finalize();
    return 0;
  }

  char** argp = args.data();
  LAMMPS* lmp = new LAMMPS(nargs, argp, MPI_COMM_WORLD);
  if (cure) apply_triclinic_cure(lmp->domain);
  register_styles(lmp);
  if (rank == 0 && lmp->screen)
    std::fprintf(lmp->screen, "mkt-liggghts %s: triclinic cure %s\n",
                 MKT_LIGGGHTS_DRIVER_VERSION, cure ? "applied" : "NOT applied");
  if (rank == 0 && lmp->logfile)
    std::fprintf(lmp->logfile, "mkt-liggghts %s: triclinic cure %s\n",
                 MKT_LIGGGHTS_DRIVER_VERSION, cure ? "applied" : "NOT applied");
  lmp->input->file();
  delete lmp;
  MPI_Finalize();
  return 0;
}
