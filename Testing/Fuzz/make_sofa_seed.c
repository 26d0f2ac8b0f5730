/* Writes a minimal SOFA SimpleFreeFieldHRIR file (netCDF-4) for the fuzz seed corpus:
   M directions, R = 2 ears, N taps, E = 1, I = 1, C = 3.
   Usage: make_sofa_seed OUT.sofa M N RATE [DELAY]  */
#include <netcdf.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>

#define CHECK(x) do { int e_ = (x); if (e_) { fprintf(stderr, "%s: %s\n", #x, nc_strerror(e_)); exit(1); } } while (0)

static void text(int nc, int var, const char* name, const char* value)
{
  CHECK(nc_put_att_text(nc, var, name, strlen(value), value));
}

int main(int argc, char** argv)
{
  if (argc < 5) { fprintf(stderr, "usage\n"); return 2; }
  const int M = atoi(argv[2]), N = atoi(argv[3]);
  const double rate = atof(argv[4]);
  const double delay = argc > 5 ? atof(argv[5]) : 0.0;
  int nc;
  CHECK(nc_create(argv[1], NC_NETCDF4 | NC_CLOBBER, &nc));
  text(nc, NC_GLOBAL, "Conventions", "SOFA");
  text(nc, NC_GLOBAL, "Version", "1.0");
  text(nc, NC_GLOBAL, "SOFAConventions", "SimpleFreeFieldHRIR");
  text(nc, NC_GLOBAL, "SOFAConventionsVersion", "1.0");
  text(nc, NC_GLOBAL, "APIName", "SonicVolume fuzz seed");
  text(nc, NC_GLOBAL, "APIVersion", "1.0.0");
  text(nc, NC_GLOBAL, "DataType", "FIR");
  text(nc, NC_GLOBAL, "RoomType", "free field");
  text(nc, NC_GLOBAL, "Title", "seed");
  int dI, dC, dR, dE, dN, dM;
  CHECK(nc_def_dim(nc, "I", 1, &dI));
  CHECK(nc_def_dim(nc, "C", 3, &dC));
  CHECK(nc_def_dim(nc, "R", 2, &dR));
  CHECK(nc_def_dim(nc, "E", 1, &dE));
  CHECK(nc_def_dim(nc, "N", N, &dN));
  CHECK(nc_def_dim(nc, "M", M, &dM));
  int vLP, vRP, vSP, vEP, vLV, vLU, vIR, vSR, vD;
  int ic[2] = { dI, dC }, rci[3] = { dR, dC, dI }, mc[2] = { dM, dC }, eci[3] = { dE, dC, dI };
  int mrn[3] = { dM, dR, dN }, ir[2] = { dI, dR };
  CHECK(nc_def_var(nc, "ListenerPosition", NC_DOUBLE, 2, ic, &vLP));
  text(nc, vLP, "Type", "cartesian"); text(nc, vLP, "Units", "metre");
  CHECK(nc_def_var(nc, "ReceiverPosition", NC_DOUBLE, 3, rci, &vRP));
  text(nc, vRP, "Type", "cartesian"); text(nc, vRP, "Units", "metre");
  CHECK(nc_def_var(nc, "SourcePosition", NC_DOUBLE, 2, mc, &vSP));
  text(nc, vSP, "Type", "spherical"); text(nc, vSP, "Units", "degree, degree, metre");
  CHECK(nc_def_var(nc, "EmitterPosition", NC_DOUBLE, 3, eci, &vEP));
  text(nc, vEP, "Type", "cartesian"); text(nc, vEP, "Units", "metre");
  CHECK(nc_def_var(nc, "ListenerView", NC_DOUBLE, 2, ic, &vLV));
  text(nc, vLV, "Type", "cartesian"); text(nc, vLV, "Units", "metre");
  CHECK(nc_def_var(nc, "ListenerUp", NC_DOUBLE, 2, ic, &vLU));
  text(nc, vLU, "Type", "cartesian"); text(nc, vLU, "Units", "metre");
  CHECK(nc_def_var(nc, "Data.IR", NC_DOUBLE, 3, mrn, &vIR));
  CHECK(nc_def_var(nc, "Data.SamplingRate", NC_DOUBLE, 1, &dI, &vSR));
  text(nc, vSR, "Units", "hertz");
  CHECK(nc_def_var(nc, "Data.Delay", NC_DOUBLE, 2, ir, &vD));
  CHECK(nc_enddef(nc));
  double zero3[3] = { 0, 0, 0 }, view[3] = { 1, 0, 0 }, up[3] = { 0, 0, 1 };
  double ears[6] = { 0, 0.09, 0, 0, -0.09, 0 };
  CHECK(nc_put_var_double(nc, vLP, zero3));
  CHECK(nc_put_var_double(nc, vRP, ears));
  CHECK(nc_put_var_double(nc, vEP, zero3));
  CHECK(nc_put_var_double(nc, vLV, view));
  CHECK(nc_put_var_double(nc, vLU, up));
  double* sp = malloc(sizeof(double) * 3 * M);
  for (int m = 0; m < M; ++m) { sp[3 * m] = 360.0 * m / M; sp[3 * m + 1] = (m % 3 - 1) * 30.0; sp[3 * m + 2] = 1.2; }
  CHECK(nc_put_var_double(nc, vSP, sp));
  double* irv = calloc((size_t)M * 2 * N, sizeof(double));
  for (int m = 0; m < M; ++m)
    for (int r = 0; r < 2; ++r)
      for (int n = 0; n < N; ++n)
        irv[((size_t)m * 2 + r) * N + n] = (n == (m + r) % N ? 0.8 : 0.0) + 0.01 * sin(n + m + r);
  CHECK(nc_put_var_double(nc, vIR, irv));
  CHECK(nc_put_var_double(nc, vSR, &rate));
  double d[2] = { delay, delay };
  CHECK(nc_put_var_double(nc, vD, d));
  CHECK(nc_close(nc));
  return 0;
}
