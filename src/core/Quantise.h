#pragma once
// Colour quantisation for a palette of at most 256 colours (a GIF's): the colours of a set of
// frames counted into cells (exact while they are few, pooled by their top bits past that), a
// palette chosen for them by a variance-minimising median cut and k-means, and each cell's
// nearest palette colour. No I/O: io/Animation.cpp writes the GIF with it.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace lightlab::core {

constexpr std::uint32_t rgbOf(const std::uint8_t* p) {
    return std::uint32_t(p[0]) << 16 | std::uint32_t(p[1]) << 8 | p[2];
}

// The colours the frames hold, each with how many pixels have it. Exact colours while there are at
// most CELL_LIMIT of them; past that, colours that share their top 7 (then 6, 5 ...) bits in every
// channel are pooled into one cell that stands for them by its mean, so that memory and the
// quantiser's time stay bounded whatever the frames hold (noise included). A render's shaded
// surfaces have some tens of thousands of colours, kept exact. Cells are found through an
// open-addressing table of twice CELL_LIMIT slots (2 MiB), at most half full.
inline constexpr std::size_t CELL_LIMIT = std::size_t(1) << 17;

class ColourCells {
public:
    struct Cell {
        std::uint64_t count = 0, r = 0, g = 0, b = 0;  // pixels, and the sums of their channels
        std::uint32_t key = 0;                         // the colour with the pooled bits cleared
        std::array<float, 3> mean() const {
            const double n = double(count);
            return {float(double(r) / n), float(double(g) / n), float(double(b) / n)};
        }
    };

    ColourCells() : mSlots(SLOTS) {}

    // Counts an RGBA frame's pixels; with skipTransparent, those of alpha < 128 are left out.
    void add(const std::uint8_t* rgba, std::size_t pixels, bool skipTransparent) {
        // Runs of one colour (a render's background) are counted once.
        std::uint32_t colour = 0, run = 0;
        for (std::size_t i = 0; i < pixels; ++i, rgba += 4) {
            if (skipTransparent && rgba[3] < 128) continue;
            const std::uint32_t c = rgbOf(rgba);
            if (run && c == colour) {
                ++run;
                continue;
            }
            if (run) count(colour, run);
            colour = c;
            run = 1;
        }
        if (run) count(colour, run);
    }

    const std::vector<Cell>& cells() const { return mCells; }

    // The index in cells() of the cell that holds `rgb`, a colour that was counted.
    std::uint32_t cellOf(std::uint32_t rgb) const { return mSlots[find(rgb & mMask)].cell; }

private:
    static constexpr std::uint32_t EMPTY = 0xffffffff;  // no colour's key (colours have 24 bits)
    static constexpr int SLOT_BITS = 18;
    static constexpr std::size_t SLOTS = std::size_t(1) << SLOT_BITS;
    static_assert(SLOTS >= 2 * CELL_LIMIT);
    struct Slot {
        std::uint32_t key = EMPTY;
        std::uint32_t cell = 0;
    };

    std::size_t find(std::uint32_t key) const {
        std::size_t i = std::uint32_t(key * 2654435761u) >> (32 - SLOT_BITS);  // Fibonacci hashing
        while (mSlots[i].key != key && mSlots[i].key != EMPTY) i = (i + 1) & (SLOTS - 1);
        return i;
    }

    Cell& cellFor(std::uint32_t key) {
        Slot& slot = mSlots[find(key)];
        if (slot.key == EMPTY) {
            slot = {key, std::uint32_t(mCells.size())};
            mCells.push_back({.key = key});
        }
        return mCells[slot.cell];
    }

    void count(std::uint32_t rgb, std::uint32_t n) {
        Cell& cell = cellFor(rgb & mMask);
        cell.count += n;
        cell.r += std::uint64_t(rgb >> 16) * n;
        cell.g += std::uint64_t((rgb >> 8) & 0xff) * n;
        cell.b += std::uint64_t(rgb & 0xff) * n;
        if (mCells.size() > CELL_LIMIT) coarsen();
    }

    // Pools the cells one bit a channel coarser until they are few enough again.
    void coarsen() {
        while (mCells.size() > CELL_LIMIT) {
            ++mShift;
            const std::uint32_t channel = (0xffu << mShift) & 0xffu;
            mMask = channel << 16 | channel << 8 | channel;
            const std::vector<Cell> finer = std::move(mCells);
            mCells.clear();
            std::fill(mSlots.begin(), mSlots.end(), Slot{});
            for (const Cell& f : finer) {
                Cell& cell = cellFor(f.key & mMask);
                cell.count += f.count;
                cell.r += f.r;
                cell.g += f.g;
                cell.b += f.b;
            }
        }
    }

    int mShift = 0;
    std::uint32_t mMask = 0xffffff;
    std::vector<Slot> mSlots;
    std::vector<Cell> mCells;
};

struct Quantised {
    std::vector<std::array<std::uint8_t, 3>> palette;
    std::vector<std::uint8_t> cellIndex;  // per cell of ColourCells::cells(), its palette index
};

// At most `size` colours for the cells: theirs where they are few enough, else by median cut and
// k-means, each cell then taking its nearest palette colour.
Quantised quantise(const std::vector<ColourCells::Cell>& cells, std::size_t size);

}  // namespace lightlab::core
