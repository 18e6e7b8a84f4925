#pragma once
// A value that may change with time, as case.json gives it: a number (a
// constant) or a table of (time, value) rows with step or linear
// interpolation. Before the first time the first value holds, after the last
// time the last one (a schedule ends by holding its final setting). Times must
// increase strictly; anything else is an input error at its row.
//   "thrust": 14500
//   "thrust": {"table": [[0, 15000], [47, 25000], [90.5, 30000]], "interpolation": "step"}
// With "step" the value at a table time is that row's (it switches at t_i).
#include "Export.hpp"
#include "dictionary/Dict.hpp"

#include <vector>

namespace numels::time {

class NUMELS_API TimeSeries {
public:
    enum class Interpolation { step, linear };

    /// A constant.
    explicit TimeSeries(double value = 0.0);
    /// Rows of (time, value); throws InputError naming `where` for times out of order.
    TimeSeries(std::vector<double> times, std::vector<double> values, Interpolation interpolation,
               const std::string& where);
    /// The number or table object of `dict`'s key `key`; `unit` is shown in errors.
    static TimeSeries read(const Dict& dict, const std::string& key, const std::string& unit);

    double operator()(double t) const;
    bool constant() const { return times_.size() <= 1; }
    const std::vector<double>& times() const { return times_; }

private:
    std::vector<double> times_;
    std::vector<double> values_;
    Interpolation interpolation_ = Interpolation::step;
};

}  // namespace numels::time
