// Car series (base/car_series.hpp) read from a full-order snapshot dataset.
#pragma once

#include <filesystem>
#include <vector>

#include "overtake/base/car_series.hpp"

namespace overtake::io {

/// Every car of `dataset`, one entry per exchange step: X/L from cars[0]'s features, the six
/// loads, yaw, and the lateral displacement from `initial_y[i]` for car i (the scenario's start)
/// or from the car's first recorded step when `initial_y` is empty. FileError or InputError
/// naming the file when it is not a readable dataset or the counts differ.
std::vector<base::CarSeries> read_car_series(const std::filesystem::path& dataset, const std::vector<double>& initial_y = {});

/// The same as a run's plots show them: from the end of the start-up load ramp
/// (base::kLoadRampSeconds) on, yaw in degrees.
std::vector<base::CarSeries> plot_series(const std::filesystem::path& dataset, const std::vector<double>& initial_y = {});

}  // namespace overtake::io
