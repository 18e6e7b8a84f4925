#include "time/TimeSeries.hpp"

#include "InputError.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace numels::time {

namespace {
std::string seconds(double t) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.10g", t);
    return text;
}
}  // namespace

TimeSeries::TimeSeries(double value) : times_{0.0}, values_{value} {}

TimeSeries::TimeSeries(std::vector<double> times, std::vector<double> values, Interpolation interpolation,
                       const std::string& where)
    : times_(std::move(times)), values_(std::move(values)), interpolation_(interpolation) {
    if (times_.empty() || times_.size() != values_.size())
        throw InputError(where + ": expected rows of [time, value], at least one");
    for (std::size_t i = 0; i < times_.size(); ++i) {
        if (!std::isfinite(times_[i]) || !std::isfinite(values_[i]))
            throw InputError(where + "[" + std::to_string(i) + "]: expected finite numbers");
        if (i > 0 && !(times_[i] > times_[i - 1]))
            throw InputError(where + "[" + std::to_string(i) + "]: time " + seconds(times_[i]) +
                             " s is out of time order (after " + seconds(times_[i - 1]) +
                             " s); the times of a table must increase");
    }
}

TimeSeries TimeSeries::read(const Dict& dict, const std::string& key, const std::string& unit) {
    const Dict d = dict.sub(key);
    if (d.json().is_number()) return TimeSeries(d.as<double>());
    if (!d.isObject())
        d.fail("expected a number [" + unit + "] or {\"table\": [[t, value], ...], \"interpolation\": \"step\"}");
    for (const auto& k : d.keys())
        if (k != "table" && k != "interpolation")
            d.fail("unknown key \"" + k + "\" of a time table (keys: table, interpolation)");
    if (!d.has("table")) d.fail("a time table needs \"table\": [[t, value], ...]");
    const std::string how = d.has("interpolation") ? d.get<std::string>("interpolation") : "linear";
    if (how != "step" && how != "linear")
        d.sub("interpolation").fail("expected \"step\" or \"linear\", found \"" + how + "\"");
    const Dict rows = d.sub("table");
    if (!rows.isArray() || rows.json().empty()) rows.fail("expected rows of [time [s], value [" + unit + "]]");
    std::vector<double> t, v;
    for (std::size_t i = 0; i < rows.json().size(); ++i) {
        const Dict row = rows.at(i);
        if (!row.isArray() || row.json().size() != 2 || !row.json()[0].is_number() || !row.json()[1].is_number())
            row.fail("expected [time [s], value [" + unit + "]], found " + Dict::show(row.json()));
        t.push_back(row.json()[0].get<double>());
        v.push_back(row.json()[1].get<double>());
        if (i > 0 && !(t[i] > t[i - 1]))
            row.fail("time " + seconds(t[i]) + " s is out of time order (after " + seconds(t[i - 1]) +
                     " s); the times of a table must increase");
    }
    return TimeSeries(std::move(t), std::move(v), how == "step" ? Interpolation::step : Interpolation::linear,
                      rows.path());
}

double TimeSeries::operator()(double t) const {
    if (t <= times_.front()) return values_.front();
    if (t >= times_.back()) return values_.back();
    // The last row at or before t.
    const std::size_t i = static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin()) - 1;
    if (interpolation_ == Interpolation::step) return values_[i];
    const double s = (t - times_[i]) / (times_[i + 1] - times_[i]);
    return values_[i] + s * (values_[i + 1] - values_[i]);
}

}  // namespace numels::time
