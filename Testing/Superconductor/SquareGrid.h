// The square sampling grids the superconductor tests generate lattices on.
#ifndef SonicVolume_Testing_SquareGrid_h
#define SonicVolume_Testing_SquareGrid_h

#include "VortexLattice.h"

/// n x n points with spacing h from (x0, y0).
inline sonicvolume::vortex::Grid2D SquareGrid(int n, double h, double x0, double y0)
{
  sonicvolume::vortex::Grid2D g;
  g.nx = g.ny = n;
  g.spacing[0] = g.spacing[1] = h;
  g.origin[0] = x0;
  g.origin[1] = y0;
  return g;
}

#endif
