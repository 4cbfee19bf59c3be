#include "overtake/python/convert.hpp"

#include <cmath>
#include <cstdlib>

#include "overtake/base/error.hpp"

namespace overtake::python {

namespace {

// A scalar's text as YAML 1.2's core schema types it.
py::object scalar(const std::string& s) {
  if (s == "true" || s == "True" || s == "TRUE") return py::bool_(true);
  if (s == "false" || s == "False" || s == "FALSE") return py::bool_(false);
  if (s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL") return py::none();
  char* end = nullptr;
  const long long i = std::strtoll(s.c_str(), &end, 10);
  if (end != s.c_str() && *end == '\0') return py::int_(i);
  const double d = std::strtod(s.c_str(), &end);
  if (end != s.c_str() && *end == '\0') return py::float_(d);
  if (s == ".inf" || s == ".Inf") return py::float_(INFINITY);
  if (s == "-.inf" || s == "-.Inf") return py::float_(-INFINITY);
  if (s == ".nan" || s == ".NaN") return py::float_(NAN);
  return py::str(s);
}

}  // namespace

py::object to_python(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      py::dict d;
      for (const auto& kv : node) d[py::str(kv.first.Scalar())] = to_python(kv.second);
      return d;
    }
    case YAML::NodeType::Sequence: {
      py::list l;
      for (const auto& v : node) l.append(to_python(v));
      return l;
    }
    case YAML::NodeType::Scalar:
      // A quoted scalar is a string whatever it looks like.
      return node.Tag() == "!" ? py::object(py::str(node.Scalar())) : scalar(node.Scalar());
    default:
      return py::none();
  }
}

YAML::Node to_yaml(py::handle value, const std::string& where) {
  if (value.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::bool_>(value)) return YAML::Node(value.cast<bool>());
  if (py::isinstance<py::int_>(value)) return YAML::Node(value.cast<long long>());
  if (py::isinstance<py::float_>(value)) return YAML::Node(value.cast<double>());
  if (py::isinstance<py::str>(value)) return YAML::Node(value.cast<std::string>());
  if (py::isinstance<py::dict>(value)) {
    YAML::Node n(YAML::NodeType::Map);
    for (const auto& kv : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(kv.first))
        throw base::InputError(where, py::repr(kv.first).cast<std::string>(), "keys must be strings");
      const std::string key = kv.first.cast<std::string>();
      n[key] = to_yaml(kv.second, where + "." + key);
    }
    return n;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    YAML::Node n(YAML::NodeType::Sequence);
    std::size_t i = 0;
    for (const auto& v : value) n.push_back(to_yaml(v, where + "[" + std::to_string(i++) + "]"));
    return n;
  }
  // numpy scalars (numpy.float64, numpy.int64, numpy.bool_) and anything else numeric.
  if (py::hasattr(value, "item") && py::hasattr(value, "dtype")) return to_yaml(value.attr("item")(), where);
  throw base::InputError(where, "", "expected a number, string, bool, None, list or dict, got " + py::str(value.get_type()).cast<std::string>());
}

std::vector<io::Override> to_overrides(py::handle overrides) {
  std::vector<io::Override> out;
  if (overrides.is_none()) return out;
  if (!py::isinstance<py::dict>(overrides))
    throw base::InputError("overrides", "", "expected a dict of key paths to values, e.g. {\"wind.speed\": 12}");
  for (const auto& kv : overrides.cast<py::dict>()) {
    if (!py::isinstance<py::str>(kv.first)) throw base::InputError("overrides", py::repr(kv.first).cast<std::string>(), "keys must be key paths (strings)");
    const std::string key = kv.first.cast<std::string>();
    out.push_back({key, to_yaml(kv.second, "overrides['" + key + "']"), "overrides['" + key + "']"});
  }
  return out;
}

py::array_t<double> adopt(std::vector<double>&& values) {
  auto* owned = new std::vector<double>(std::move(values));
  py::capsule base(owned, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  return py::array_t<double>({static_cast<py::ssize_t>(owned->size())}, {static_cast<py::ssize_t>(sizeof(double))}, owned->data(), base);
}

}  // namespace overtake::python
