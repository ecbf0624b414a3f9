// Includes just the LDE flux header and checks consistency F(q, q) = exact flux.
#include <cmath>
#include <cstdio>
#include <hilde/flux/low_diffusion_ecusp.hpp>
#include <hilde/flux/physical_flux.hpp>

int main() {
  const hilde::gas::IdealGas<2> gas(1.4);
  hilde::gas::IdealGas<2>::Primitive w;
  w.rho = 1.2;
  w.u << 0.3, -0.1;
  w.p = 0.9;
  const auto q = gas.to_conserved(w);
  hilde::flux::FaceGeometry<2> face;
  face.normal << 0.6, 0.8;
  const auto f = hilde::flux::LowDiffusionECusp{}(q, q, face, gas);
  const auto e = hilde::flux::physical_flux(q, face, gas);
  const double err = (f - e).cwiseAbs().maxCoeff();
  std::printf("hilde consumer: |F(q,q) - f(q)| = %.3e\n", err);
  return err < 1e-13 ? 0 : 1;
}
