// magDEM: ParaView's JSON index of a file series (<stem>.vtp.series), the
// times of the frames that ParaView opens as one time series:
//
//     { "file-series-version" : "1.0",
//       "files" : [ { "name" : "<stem>_0.vtp", "time" : 0 }, ... ] }
//
// Usage
//     SeriesIndex index(directory + "/particles.vtp.series");
//     index.add("particles_3.vtp", t);   // rewrites the index file
//     index.frameCount();                // the next frame's number
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace magDEM {

class SeriesIndex {
public:
    explicit SeriesIndex(std::string path);

    // Append a frame (file name relative to the index) and rewrite the
    // index atomically (never half written).
    void add(const std::string& name, double time);

    // Continue an existing index from time t: keep its frames up to t (the
    // restart state itself), drop the later ones (a restarted run rewrites
    // them).
    void resume(double t);

    std::size_t frameCount() const { return frames_.size(); }
    const std::string& path() const { return path_; }

private:
    void write() const;

    std::string path_;
    std::vector<std::pair<std::string, double>> frames_;
};

} // namespace magDEM
