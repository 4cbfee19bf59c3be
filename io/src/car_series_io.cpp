#include "overtake/io/car_series_io.hpp"

#include <string>

#include "overtake/base/conventions.hpp"
#include "overtake/base/error.hpp"
#include "overtake/io/snapshots.hpp"

namespace overtake::io {

std::vector<base::CarSeries> read_car_series(const std::filesystem::path& dataset, const std::vector<double>& initial_y) {
  const SnapshotReader r(dataset);
  const std::vector<double> t = r.time();
  const Eigen::MatrixXd f0 = r.features(0);
  std::vector<base::CarSeries> out;
  if (!initial_y.empty() && initial_y.size() != r.cars().size())
    throw base::InputError(dataset.string(), "/cars", "has " + std::to_string(r.cars().size()) + " cars, " + std::to_string(initial_y.size()) +
                                                          " initial positions were given");
  for (std::size_t i = 0; i < r.cars().size(); ++i) {
    const Eigen::MatrixXd loads = r.loads(i), st = r.state(i);
    const double y0 = initial_y.empty() ? (st.rows() > 0 ? st(0, 1) : 0.0) : initial_y[i];
    base::CarSeries s;
    s.car = r.cars()[i].name;
    s.t = t;
    for (std::size_t k = 0; k < t.size(); ++k) {
      const auto row = static_cast<Eigen::Index>(k);
      s.xl.push_back(f0(row, base::kXOverL));
      s.drag.push_back(-loads(row, 0));
      s.side.push_back(loads(row, 1));
      s.lift.push_back(loads(row, 2));
      s.roll_moment.push_back(loads(row, 3));
      s.pitch_moment.push_back(loads(row, 4));
      s.yaw_moment.push_back(loads(row, 5));
      s.yaw.push_back(st(row, 2));
      s.lateral.push_back(st(row, 1) - y0);
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<base::CarSeries> plot_series(const std::filesystem::path& dataset, const std::vector<double>& initial_y) {
  std::vector<base::CarSeries> out;
  for (const base::CarSeries& s : read_car_series(dataset, initial_y)) out.push_back(base::plotted(s, base::kLoadRampSeconds));
  return out;
}

}  // namespace overtake::io
