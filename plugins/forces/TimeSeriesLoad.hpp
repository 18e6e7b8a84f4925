#pragma once
// force `timeSeries`: a force and a moment read from a CSV file of rows
//     t, Fx, Fy, Fz, Mx, My, Mz        [s, N, N, N, N m, N m, N m]
// in the axes of `frame` (inertial, or body: the load turns with the body),
// the force at the centre of mass and the moment about it. Between rows each
// column is interpolated linearly in t; before the first row the first one
// holds, after the last row the last one (as time tables do, TimeSeries.hpp).
// A measured or computed load history (a towline, a wave load from another
// code) replayed on a body.
//
// The file: comma-separated; its first line (after blank lines and lines
// starting with #, which are skipped anywhere) is a header naming the seven
// columns in this order, each name optionally followed by a unit ("t [s]",
// "Fx (N)"; "time" for t; case-insensitive); then one row a line, times
// increasing strictly. A relative `file` is taken from the folder of the
// case.json the key is read from (the case folder), an absolute one as is.
// A missing file, a wrong header, a row with other than seven columns, a field
// that is not a finite number and a time out of order are input errors that
// name the file and line.
//   {"type": "timeSeries", "file": "loads/towline.csv", "frame": "body"}
#include "body/ForceModel.hpp"

#include <array>
#include <filesystem>
#include <vector>

namespace numels::body {

class TimeSeriesLoad : public ForceModel {
public:
    TimeSeriesLoad(const ForceContext& context, const Dict& dict);
    static ParamSpec parameters();
    Wrench compute(const RigidBodyState& state, double time, const FlowView& flow) const override;

    /// Where `file` of `dict` is: as given when absolute, else from the folder of dict.file().
    static std::filesystem::path resolve(const Dict& dict, const std::string& file);

private:
    void read(const Dict& dict, const std::filesystem::path& path);

    std::vector<double> times_;
    std::vector<std::array<double, 6>> loads_;  ///< Fx Fy Fz Mx My Mz of each row
    bool bodyFrame_;
};

}  // namespace numels::body
