#include "oxfric/probe/pair_energy.hpp"

#include <cmath>

#include "oxfric/common/errors.hpp"

namespace oxfric::probe {

PairEnergy direct_interaction_energy(const SlabSystem& s, const ForceField& ff,
                                     const Interaction& in, double coulomb_constant,
                                     const Eigen::Vector3d& d) {
  if (!in.is_cutoff()) throw RunError("direct_interaction_energy: only cut-off Coulomb methods");
  const double rc_lj = in.lj_cutoff_A, rc_c = in.coulomb_cutoff_A;
  const double rmax = std::max(rc_lj, rc_c);
  const int mx = static_cast<int>(std::ceil(rmax / s.box_x)) + 1;
  const int my = static_cast<int>(std::ceil(rmax / s.box_y)) + 1;
  const double C = coulomb_constant / ff.dielectric;
  // DSF (Fennell & Gezelter 2006): E = C qi qj [erfc(a r)/r - erfc(a rc)/rc + fs (r - rc)],
  // fs = erfc(a rc)/rc^2 + 2a/sqrt(pi) exp(-a^2 rc^2)/rc.
  const double a = in.dsf_alpha_per_A;
  const double erfc_rc = std::erfc(a * rc_c);
  const double fs = erfc_rc / (rc_c * rc_c) + 2 * a / std::sqrt(M_PI) * std::exp(-a * a * rc_c * rc_c) / rc_c;

  const std::size_t nt = s.species.size();
  std::vector<double> eps(nt * nt), sig(nt * nt);
  for (std::size_t t1 = 0; t1 < nt; ++t1)
    for (std::size_t t2 = 0; t2 < nt; ++t2) {
      const Species& A = ff.species_for(s.species[t1], "pair sum");
      const Species& B = ff.species_for(s.species[t2], "pair sum");
      eps[t1 * nt + t2] = ff.epsilon_ij(A, B);
      sig[t1 * nt + t2] = ff.sigma_ij(A, B);
    }
  PairEnergy e;
  for (long i = 0; i < s.size(); ++i) {
    if (s.body[i] != upper) continue;
    const Eigen::Vector3d pi = s.position[i] + d;
    for (long j = 0; j < s.size(); ++j) {
      if (s.body[j] != lower) continue;
      const std::size_t tt = (s.type[i] - 1) * nt + (s.type[j] - 1);
      for (int ix = -mx; ix <= mx; ++ix)
        for (int iy = -my; iy <= my; ++iy) {
          const Eigen::Vector3d pj = s.position[j] + Eigen::Vector3d(ix * s.box_x, iy * s.box_y, 0);
          const double r = (pi - pj).norm();
          if (r < rc_lj) {
            const double sr6 = std::pow(sig[tt] / r, 6);
            e.lj += 4 * eps[tt] * (sr6 * sr6 - sr6);
          }
          if (r < rc_c) {
            const double qq = C * s.charge[i] * s.charge[j];
            if (in.coulomb == CoulombMethod::cut)
              e.coulomb += qq / r;
            else
              e.coulomb += qq * (std::erfc(a * r) / r - erfc_rc / rc_c + fs * (r - rc_c));
          }
        }
    }
  }
  return e;
}

}  // namespace oxfric::probe
