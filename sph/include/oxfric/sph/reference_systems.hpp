#pragma once
// The paper's six particle systems (Tables 1-3) as Params built in code, for the tests and
// the benchmark only. Production runs read params.yaml written by 'oxfric coarsegrain'.
// Spring constants use the paper's k^atom (Al2O3: 0.5055, 1.4943 eV/A^2; Fe2O3 from Table 1:
// 0.8380, 0.2769 eV/A^2) with the CODATA factor; bulk moduli 250 GPa (sapphire) and
// 200 GPa (hematite), common literature values (open-choices.md).
#include <string>

#include "oxfric/coarsegrain/params.hpp"

namespace oxfric::sph {

// name: A1000, A1500, A3000, F1000, F1500, F3000. InputError for others.
coarsegrain::Params reference_params(const std::string& name);
// The same system with smaller bodies (slider N x N x Nz, substrate M x M x Nz), for tests.
coarsegrain::Params reference_params_small(const std::string& name, int slider_n, int substrate_n,
                                           int n_z);

}  // namespace oxfric::sph
