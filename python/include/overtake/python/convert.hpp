// Between Python values and the product's: YAML nodes (scenarios, overrides, effective
// configurations) and numpy arrays that view C++ data without copying it.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>
#include <vector>

#include "overtake/io/scenario_io.hpp"

namespace overtake::python {

namespace py = pybind11;

/// A YAML node as Python values: mappings as dicts, sequences as lists, scalars as bool, int,
/// float, None or str (in that order of trial, as YAML 1.2's core schema reads them).
py::object to_python(const YAML::Node& node);
/// A Python value (dict, list, tuple, str, bool, int, float, None, numpy scalar) as a YAML node;
/// InputError naming `where` for anything else.
YAML::Node to_yaml(py::handle value, const std::string& where);
/// `--set`-style overrides from a dict {"wind.speed": 12, "cars[1].gap": 1.5} (None: none).
std::vector<io::Override> to_overrides(py::handle overrides);

/// A 1-D float64 array over `data`, kept alive by `owner` (no copy).
template <typename Owner>
py::array_t<double> view(const std::shared_ptr<Owner>& owner, const double* data, py::ssize_t size, py::ssize_t stride_bytes = sizeof(double)) {
  auto* keep = new std::shared_ptr<Owner>(owner);
  py::capsule base(keep, [](void* p) { delete static_cast<std::shared_ptr<Owner>*>(p); });
  return py::array_t<double>({size}, {stride_bytes}, data, base);
}

/// A 1-D float64 array that takes `values` over (no copy).
py::array_t<double> adopt(std::vector<double>&& values);

}  // namespace overtake::python
