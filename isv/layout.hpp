// The extra variables (ISVs) of the VER model as a host registers them (docs/abi.md section 4):
// for each one its plot key, name, dimension (RDIM), advection flag (IADVCT) and type (ITYPE),
// all derived from the table isv/table.hpp (the rows themselves are generated into
// isv/views.hpp). The CE group (15 values, UINISV) and the EOS group (13 values, EOSVEK) share
// the order of their first 13 entries. Values are in host units when they cross the ABI.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string>

#include "isv/table.hpp"
#include "isv/views.hpp"

namespace ver::isv {

const std::array<Variable, kCeCount>& ce_variables();
const std::array<Variable, kEosCount>& eos_variables();

/// Keys or names joined by '|'.
std::string joined_keys(std::span<const Variable> vars);
std::string joined_names(std::span<const Variable> vars);

/// RDIM column of one variable: the four exponents of its dimension, then three zeros.
std::array<double, kRdimRows> rdim(const Variable& v);

/// Initial values in host units: both phases at their reference densities (chi = S = 0).
std::array<double, kCeCount> ce_initial(double rho0, double c, double theta);
std::array<double, kEosCount> eos_initial(double c, double theta);

}  // namespace ver::isv
