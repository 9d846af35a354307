#include "dynobs/core/rolling_window.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>

namespace dynobs {

std::optional<RollingMode> ParseRollingMode(const std::string& text) {
    if (text == "off") return RollingMode::kOff;
    if (text == "on") return RollingMode::kOn;
    if (text == "auto") return RollingMode::kAuto;
    return std::nullopt;
}

template <typename T>
void ShiftCells(std::vector<T>& cells, int width, int height, const Eigen::Vector2i& shift,
                T fill) {
    static_assert(std::is_trivially_copyable_v<T>, "rows are moved with memmove");
    const int sx = shift.x(), sy = shift.y();
    if (std::abs(sx) >= width || std::abs(sy) >= height) {
        std::fill(cells.begin(), cells.end(), fill);
        return;
    }
    const auto w = static_cast<size_t>(width);
    const size_t kept = w - static_cast<size_t>(std::abs(sx));   // columns with a source
    const size_t first = static_cast<size_t>(std::max(0, -sx));  // first of them
    const size_t first_source = static_cast<size_t>(std::max(0, sx));
    // Row iy reads row iy + sy: walk away from the rows still to be read.
    for (int k = 0; k < height; ++k) {
        const int iy = sy > 0 ? k : height - 1 - k;
        T* row = cells.data() + static_cast<size_t>(iy) * w;
        const int source = iy + sy;
        if (source < 0 || source >= height) {
            std::fill(row, row + w, fill);
            continue;
        }
        const T* from = cells.data() + static_cast<size_t>(source) * w + first_source;
        std::memmove(row + first, from, kept * sizeof(T));  // same row when sy == 0: overlaps
        std::fill(row, row + first, fill);
        std::fill(row + first + kept, row + w, fill);
    }
}

template void ShiftCells<std::uint8_t>(std::vector<std::uint8_t>&, int, int, const Eigen::Vector2i&,
                                       std::uint8_t);
template void ShiftCells<double>(std::vector<double>&, int, int, const Eigen::Vector2i&, double);

Eigen::Vector2d CellsToCenter(const Eigen::Vector2d& origin, const Eigen::Vector2d& size_m,
                              double resolution_m, const Eigen::Vector2d& xy) {
    // Within 1e-9 of a cell counts as whole: a move of k cells is not lost to rounding.
    const auto whole = [](double cells) { return std::trunc(cells + std::copysign(1e-9, cells)); };
    const Eigen::Vector2d cells = (xy - 0.5 * size_m - origin) / resolution_m;
    return {whole(cells.x()), whole(cells.y())};
}

bool ReachesPastEdge(const Eigen::Vector2d& origin, const Eigen::Vector2d& size_m,
                     const Eigen::Vector2d& xy, double range_m) {
    return (xy.array() - range_m < origin.array()).any() ||
           (xy.array() + range_m > (origin + size_m).array()).any();
}

}  // namespace dynobs
