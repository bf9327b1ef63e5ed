/*---------------------------------------------------------------------------*\
    mkt: the Chialvo & Sundaresan (2013) modified kinetic theory for OpenFOAM
-------------------------------------------------------------------------------
    Copyright (C) 2026 mkt contributors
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

Description
    Solver-family guard of the plug-in libraries.

    Both Euler-Euler solver families of OpenFOAM v1912 define classes of the
    same names (phaseModel, twoPhaseSystem, kineticTheoryModels::radialModel,
    ...) in different libraries. Loading one family's libraries into the other
    family's solver registers every stock model a second time in the run-time
    selection tables ("Duplicate entry constant in runtime selection table
    diameterModel") and the process aborts with a stack trace, inside the
    stock libraries' static initialisers, before any code of the plug-in runs.

    This tiny library depends on nothing of either family and is the last
    DT_NEEDED entry of the plug-in library of its family; glibc's depth-first
    sort of the initialisers (glibc 2.36, Debian 12) then runs its initialiser
    before those of the family's stock libraries (measured: with the guard
    first in DT_NEEDED it runs after them). It refuses to continue, with a
    clear message and exit status 1, when a library of another family is
    already in the process. The marker libraries of the three families:

        twoPhaseEulerFoam (libmktKineticTheoryModels.so):
            libcompressibleTwoPhaseSystem.so,
            libphaseCompressibleTurbulenceModels.so
        reactingTwoPhaseEulerFoam (libmktReactingKineticTheoryModels.so):
            libreactingTwoPhaseSystem.so,
            libtwoPhaseReactingTurbulenceModels.so
        reactingMultiphaseEulerFoam (libmktMultiphaseKineticTheoryModels.so):
            libreactingMultiphaseSystem.so,
            libmultiphaseReactingTurbulenceModels.so

    (the two reacting families share libreactingPhaseSystem.so and its
    phaseModel, but both turbulence libraries make the same run-time tables
    of PhaseCompressibleTurbulenceModel<phaseModel>).

    Applications of neither family (blockMesh, decomposePar, ...) load either
    plug-in without complaint. MKT_DISABLE_FAMILY_GUARD=1 in the environment
    switches the check off (to see the stock failure).

\*---------------------------------------------------------------------------*/

#include <link.h>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#if defined(MKT_FAMILY_TWOPHASEEULERFOAM)
    #define MKT_GUARD_LIB "libmktKineticTheoryModels.so"
    #define MKT_GUARD_FAMILY "twoPhaseEulerFoam"
#elif defined(MKT_FAMILY_REACTINGTWOPHASEEULERFOAM)
    #define MKT_GUARD_LIB "libmktReactingKineticTheoryModels.so"
    #define MKT_GUARD_FAMILY "reactingTwoPhaseEulerFoam"
#elif defined(MKT_FAMILY_REACTINGMULTIPHASEEULERFOAM)
    #define MKT_GUARD_LIB "libmktMultiphaseKineticTheoryModels.so"
    #define MKT_GUARD_FAMILY "reactingMultiphaseEulerFoam"
#else
    #error "mkt: define MKT_FAMILY_TWOPHASEEULERFOAM, MKT_FAMILY_REACTINGTWOPHASEEULERFOAM or MKT_FAMILY_REACTINGMULTIPHASEEULERFOAM"
#endif

//- A marker library of a solver family and the family's plug-in
struct mktFamilyLib
{
    const char* lib;
    const char* family;
    const char* plugin;
};

static const mktFamilyLib mktFamilyLibs[] =
{
    {
        "libcompressibleTwoPhaseSystem.so",
        "twoPhaseEulerFoam", "libmktKineticTheoryModels.so"
    },
    {
        "libphaseCompressibleTurbulenceModels.so",
        "twoPhaseEulerFoam", "libmktKineticTheoryModels.so"
    },
    {
        "libreactingTwoPhaseSystem.so",
        "reactingTwoPhaseEulerFoam", "libmktReactingKineticTheoryModels.so"
    },
    {
        "libtwoPhaseReactingTurbulenceModels.so",
        "reactingTwoPhaseEulerFoam", "libmktReactingKineticTheoryModels.so"
    },
    {
        "libreactingMultiphaseSystem.so",
        "reactingMultiphaseEulerFoam", "libmktMultiphaseKineticTheoryModels.so"
    },
    {
        "libmultiphaseReactingTurbulenceModels.so",
        "reactingMultiphaseEulerFoam", "libmktMultiphaseKineticTheoryModels.so"
    },
    {nullptr, nullptr, nullptr}
};

namespace
{

struct mktFound
{
    const char* path;
    const mktFamilyLib* entry;
};

int mktFindForeign(struct dl_phdr_info* info, size_t, void* data)
{
    const char* path = info->dlpi_name;
    if (!path || !*path)
    {
        return 0;
    }
    const char* base = std::strrchr(path, '/');
    base = base ? base + 1 : path;
    for (const mktFamilyLib* n = mktFamilyLibs; n->lib; ++n)
    {
        if
        (
            std::strcmp(n->family, MKT_GUARD_FAMILY) != 0
         && std::strcmp(base, n->lib) == 0
        )
        {
            static_cast<mktFound*>(data)->path = path;
            static_cast<mktFound*>(data)->entry = n;
            return 1;
        }
    }
    return 0;
}

__attribute__((constructor))
void mktFamilyGuard()
{
    if (std::getenv("MKT_DISABLE_FAMILY_GUARD"))
    {
        return;
    }

    mktFound found{nullptr, nullptr};
    dl_iterate_phdr(mktFindForeign, &found);

    if (found.path)
    {
        const char* msg =
            "\n--> mkt FATAL ERROR: " MKT_GUARD_LIB " is the plug-in for the "
            MKT_GUARD_FAMILY " solver family,\n"
            "    but this process already contains %s\n"
            "    of the %s family. The two families"
            " define the same class\n"
            "    names; loading one into the other corrupts the run-time"
            " selection tables.\n"
            "    Use libs (\"%s\") with %s.\n\n";
        const mktFamilyLib& e = *found.entry;
        std::fprintf(stdout, msg, found.path, e.family, e.plugin, e.family);
        std::fflush(stdout);
        std::fprintf(stderr, msg, found.path, e.family, e.plugin, e.family);
        std::fflush(stderr);
        std::_Exit(1);
    }
}

} // End anonymous namespace

// ************************************************************************* //
