#include "io/Animation.h"

#include "core/Text.h"
#include "io/AtomicFile.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <gif_lib.h>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>
#include <vector>
#include <webp/encode.h>
#include <webp/mux.h>

namespace lightlab::io {
namespace {

std::string cannotWrite(const std::filesystem::path& path) {
    return "cannot write " + core::quoted(path.string()) + ": ";
}

std::string sizeText(int width, int height) { return std::to_string(width) + " x " + std::to_string(height); }

std::string fpsText(double fps) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", fps);
    return text;
}

// The failures writeFileAtomically would meet at finish(), found before the caller renders a frame.
void checkWritable(const std::filesystem::path& path) {
    if (path.filename().empty()) throw std::runtime_error(cannotWrite(path) + "the path names no file");
    struct stat status {};
    if (stat(path.c_str(), &status) == 0 && S_ISDIR(status.st_mode))
        throw std::runtime_error(cannotWrite(path) + writeFailureReason(EISDIR, path));
    const std::filesystem::path folder = folderOf(path);
    int error = 0;
    if (stat(folder.c_str(), &status) != 0)
        error = errno;
    else if (!S_ISDIR(status.st_mode))
        error = ENOTDIR;
    else if (access(folder.c_str(), W_OK | X_OK) != 0)
        error = errno;
    if (error) throw std::runtime_error(cannotWrite(path) + writeFailureReason(error, path));
}

// ---- colours: counted, quantised, mapped -----------------------------------------------------

constexpr std::uint32_t rgbOf(const std::uint8_t* p) {
    return std::uint32_t(p[0]) << 16 | std::uint32_t(p[1]) << 8 | p[2];
}

// The colours the frames hold, each with how many pixels have it. Exact colours while there are at
// most CELL_LIMIT of them; past that, colours that share their top 7 (then 6, 5 ...) bits in every
// channel are pooled into one cell that stands for them by its mean, so that memory and the
// quantiser's time stay bounded whatever the frames hold (noise included). A render's shaded
// surfaces have some tens of thousands of colours, kept exact. Cells are found through an
// open-addressing table of twice CELL_LIMIT slots (2 MiB), at most half full.
constexpr std::size_t CELL_LIMIT = std::size_t(1) << 17;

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

using Colour = std::array<float, 3>;

float squared(float x) { return x * x; }

// The nearest of a palette's colours (squared RGB distance). The palette is searched in the order
// of green outward from the colour's own green, and the search stops in a direction once green
// alone is farther than the best found: some tens of colours looked at instead of 256.
class NearestColour {
public:
    explicit NearestColour(const std::vector<Colour>& palette) : mIndex(palette.size()) {
        for (std::size_t i = 0; i < palette.size(); ++i) mIndex[i] = i;
        std::sort(mIndex.begin(), mIndex.end(),
                  [&](std::size_t a, std::size_t b) { return palette[a][1] < palette[b][1]; });
        for (std::size_t i : mIndex) mSorted.push_back(palette[i]);
    }

    std::size_t operator()(const Colour& c) const {
        const std::size_t n = mSorted.size();
        std::size_t up = std::size_t(
            std::lower_bound(mSorted.begin(), mSorted.end(), c[1], [](const Colour& p, float g) { return p[1] < g; }) -
            mSorted.begin());
        std::ptrdiff_t down = std::ptrdiff_t(up) - 1;
        float best = std::numeric_limits<float>::infinity();
        std::size_t bestAt = 0;
        auto consider = [&](std::size_t i) {
            const float d =
                squared(mSorted[i][0] - c[0]) + squared(mSorted[i][1] - c[1]) + squared(mSorted[i][2] - c[2]);
            if (d < best) {
                best = d;
                bestAt = i;
            }
        };
        bool goUp = true, goDown = true;
        while (goUp || goDown) {
            if (goUp) {
                if (up < n && squared(mSorted[up][1] - c[1]) < best)
                    consider(up++);
                else
                    goUp = false;
            }
            if (goDown) {
                if (down >= 0 && squared(mSorted[std::size_t(down)][1] - c[1]) < best)
                    consider(std::size_t(down--));
                else
                    goDown = false;
            }
        }
        return mIndex[bestAt];
    }

private:
    std::vector<std::size_t> mIndex;  // the palette's index of each sorted colour
    std::vector<Colour> mSorted;
};

// A cell for the quantiser: its mean colour, weighted by its pixels.
struct Point {
    Colour c;
    double w;
};

// A range of points with their sums, for the squared error about their mean.
struct Box {
    std::size_t begin = 0, end = 0;
    double w = 0;
    std::array<double, 3> s{}, q{};  // sums of w c and w c^2 per channel

    void add(const Point& p) {
        w += p.w;
        for (int a = 0; a < 3; ++a) {
            s[a] += p.w * p.c[a];
            q[a] += p.w * p.c[a] * p.c[a];
        }
    }
    double spread(int a) const { return q[a] - s[a] * s[a] / w; }
    double error() const { return spread(0) + spread(1) + spread(2); }
    Colour mean() const { return {float(s[0] / w), float(s[1] / w), float(s[2] / w)}; }
};

Box measure(const std::vector<Point>& points, std::size_t begin, std::size_t end) {
    Box box;
    box.begin = begin;
    box.end = end;
    for (std::size_t i = begin; i < end; ++i) box.add(points[i]);
    return box;
}

// Cuts the box across its channel of largest spread where the two halves' summed squared error is
// least (a variance-minimising median cut). False where its points cannot be told apart.
bool split(std::vector<Point>& points, const Box& box, Box& low, Box& high) {
    int axis = 0;
    for (int a = 1; a < 3; ++a)
        if (box.spread(a) > box.spread(axis)) axis = a;
    std::sort(points.begin() + std::ptrdiff_t(box.begin), points.begin() + std::ptrdiff_t(box.end),
              [axis](const Point& a, const Point& b) { return a.c[axis] < b.c[axis]; });
    // The total squared error is fixed, so the best cut has the largest sum of |s|^2 / w over its halves.
    Box below;
    double best = -1;
    std::size_t bestAt = 0;
    for (std::size_t j = box.begin; j + 1 < box.end; ++j) {
        below.add(points[j]);
        if (points[j + 1].c[axis] == points[j].c[axis]) continue;
        double value = 0;
        const double wAbove = box.w - below.w;
        for (int a = 0; a < 3; ++a) {
            const double sAbove = box.s[a] - below.s[a];
            value += below.s[a] * below.s[a] / below.w + sAbove * sAbove / wAbove;
        }
        if (value > best) {
            best = value;
            bestAt = j + 1;
        }
    }
    if (bestAt == 0) return false;
    low = measure(points, box.begin, bestAt);
    high = measure(points, bestAt, box.end);
    return true;
}

// k-means (Lloyd) passes after the median cut: each palette colour moves to the mean of the
// points nearest it. The cut is close to optimal already: two passes lower the benchmark
// turntable's mean error by 1 % (further passes by hardly more), for some 15 ms.
constexpr int KMEANS_PASSES = 2;

void refine(const std::vector<Point>& points, std::vector<Colour>& palette) {
    for (int pass = 0; pass < KMEANS_PASSES; ++pass) {
        const NearestColour nearest(palette);
        std::vector<std::array<double, 4>> sums(palette.size(), {0, 0, 0, 0});
        for (const Point& p : points) {
            std::array<double, 4>& sum = sums[nearest(p.c)];
            for (int a = 0; a < 3; ++a) sum[a] += p.w * p.c[a];
            sum[3] += p.w;
        }
        for (std::size_t k = 0; k < palette.size(); ++k)
            if (sums[k][3] > 0)
                for (int a = 0; a < 3; ++a) palette[k][a] = float(sums[k][a] / sums[k][3]);
    }
}

std::array<std::uint8_t, 3> rounded(const Colour& c) {
    std::array<std::uint8_t, 3> out{};
    for (int a = 0; a < 3; ++a) out[std::size_t(a)] = std::uint8_t(std::lround(std::clamp(c[a], 0.0f, 255.0f)));
    return out;
}

struct Quantised {
    std::vector<std::array<std::uint8_t, 3>> palette;
    std::vector<std::uint8_t> cellIndex;  // per cell of ColourCells::cells(), its palette index
};

// At most `size` colours for the cells: theirs where they are few enough, else by median cut and
// k-means, each cell then taking its nearest palette colour.
Quantised quantise(const std::vector<ColourCells::Cell>& cells, std::size_t size) {
    Quantised out;
    if (cells.size() <= size) {
        for (std::size_t i = 0; i < cells.size(); ++i) {
            out.palette.push_back(rounded(cells[i].mean()));
            out.cellIndex.push_back(std::uint8_t(i));
        }
        return out;
    }
    std::vector<Point> points;
    points.reserve(cells.size());
    for (const ColourCells::Cell& cell : cells) points.push_back({cell.mean(), double(cell.count)});
    std::vector<Box> boxes{measure(points, 0, points.size())};
    while (boxes.size() < size) {
        std::size_t worst = boxes.size();
        for (std::size_t i = 0; i < boxes.size(); ++i)
            if (boxes[i].end - boxes[i].begin > 1 && boxes[i].error() > 0 &&
                (worst == boxes.size() || boxes[i].error() > boxes[worst].error()))
                worst = i;
        Box low, high;
        if (worst == boxes.size() || !split(points, boxes[worst], low, high)) break;
        boxes[worst] = low;
        boxes.push_back(high);
    }
    std::vector<Colour> palette;
    for (const Box& box : boxes) palette.push_back(box.mean());
    refine(points, palette);
    std::vector<Colour> exact;  // the palette as written, 8 bits a channel
    for (const Colour& c : palette) {
        out.palette.push_back(rounded(c));
        exact.push_back({float(out.palette.back()[0]), float(out.palette.back()[1]), float(out.palette.back()[2])});
    }
    const NearestColour nearest(exact);
    out.cellIndex.reserve(cells.size());
    for (const ColourCells::Cell& cell : cells) out.cellIndex.push_back(std::uint8_t(nearest(cell.mean())));
    return out;
}

// ---- GIF ---------------------------------------------------------------------------------------

struct GifCloser {
    void operator()(GifFileType* gif) const { EGifCloseFile(gif, nullptr); }
};
struct ColorMapFreer {
    void operator()(ColorMapObject* map) const { GifFreeMapObject(map); }
};

struct Rect {
    int left = 0, top = 0, width = 0, height = 0;
};

// The smallest rectangle holding every pixel where `a` and `b` differ; where none does, one pixel
// (a frame has to be there to keep its delay).
Rect changed(const std::vector<GifByteType>& a, const std::vector<GifByteType>& b, int width, int height) {
    const auto row = [&](const std::vector<GifByteType>& v, int y) {
        return v.data() + std::size_t(y) * std::size_t(width);
    };
    int top = 0, bottom = height - 1;
    while (top < height && std::equal(row(a, top), row(a, top) + width, row(b, top))) ++top;
    if (top == height) return {0, 0, 1, 1};
    while (std::equal(row(a, bottom), row(a, bottom) + width, row(b, bottom))) --bottom;
    int left = width, right = -1;
    for (int y = top; y <= bottom; ++y) {
        const GifByteType* p = row(a, y);
        const GifByteType* q = row(b, y);
        for (int x = 0; x < left; ++x)
            if (p[x] != q[x]) {
                left = x;
                break;
            }
        for (int x = width - 1; x > right; --x)
            if (p[x] != q[x]) {
                right = x;
                break;
            }
    }
    return {left, top, right - left + 1, bottom - top + 1};
}

// The smallest rectangle holding every pixel that is not `transparent` (one pixel where none is).
Rect opaque(const std::vector<GifByteType>& v, GifByteType transparent, int width, int height) {
    int left = width, right = -1, top = height, bottom = -1;
    for (int y = 0; y < height; ++y) {
        const GifByteType* p = v.data() + std::size_t(y) * std::size_t(width);
        int first = 0;
        while (first < width && p[first] == transparent) ++first;
        if (first == width) continue;
        int last = width - 1;
        while (p[last] == transparent) --last;
        left = std::min(left, first);
        right = std::max(right, last);
        top = std::min(top, y);
        bottom = y;
    }
    if (right < 0) return {0, 0, 1, 1};
    return {left, top, right - left + 1, bottom - top + 1};
}

// A frame's palette indices: each colour its cell's, pixels of alpha < 128 `transparent` with alpha.
void mapFrame(const core::Image& frame, const ColourCells& colours, const Quantised& quantised, bool alpha,
              GifByteType transparent, std::vector<GifByteType>& out) {
    const std::uint8_t* p = frame.pixels.data();
    std::uint32_t last = 0xffffffff;  // no colour
    GifByteType lastIndex = 0;
    for (std::size_t i = 0; i < out.size(); ++i, p += 4) {
        if (alpha && p[3] < 128) {
            out[i] = transparent;
            continue;
        }
        const std::uint32_t c = rgbOf(p);
        if (c != last) {
            last = c;
            lastIndex = quantised.cellIndex[colours.cellOf(c)];
        }
        out[i] = lastIndex;
    }
}

struct GifFrames {
    std::vector<core::Image> frames;
    ColourCells colours;
};

// Writes the whole GIF into `file`; the frames are freed as they are written.
void writeGif(std::FILE* file, const std::filesystem::path& path, GifFrames& gif, int width, int height, double fps,
              bool alpha) {
    const Quantised quantised = quantise(gif.colours.cells(), alpha ? 255 : 256);
    const int colours = int(quantised.palette.size());
    const GifByteType transparent = GifByteType(colours);  // with alpha: the index after the colours
    int mapSize = 2;
    while (mapSize < colours + (alpha ? 1 : 0)) mapSize *= 2;
    const std::unique_ptr<ColorMapObject, ColorMapFreer> map(GifMakeMapObject(mapSize, nullptr));
    if (!map) throw std::bad_alloc();
    for (int i = 0; i < colours; ++i)
        map->Colors[i] = {quantised.palette[std::size_t(i)][0], quantised.palette[std::size_t(i)][1],
                          quantised.palette[std::size_t(i)][2]};

    int error = 0;
    std::unique_ptr<GifFileType, GifCloser> out(EGifOpen(
        file,
        [](GifFileType* g, const GifByteType* data, int size) {
            return int(std::fwrite(data, 1, std::size_t(size), static_cast<std::FILE*>(g->UserData)));
        },
        &error));
    auto failed = [&](int code) {
        if (code == E_GIF_ERR_WRITE_FAILED || code == E_GIF_ERR_DISK_IS_FULL)  // a short write: say why
            return std::runtime_error(cannotWrite(path) + writeFailureReason(errno ? errno : EIO, path));
        const char* text = GifErrorString(code);
        return std::runtime_error(cannotWrite(path) + "giflib failed: " + (text ? text : std::to_string(code)));
    };
    if (!out) throw failed(error);
    auto check = [&](int result) {
        if (result == GIF_ERROR) throw failed(out->Error);
    };
    EGifSetGifVersion(out.get(), true);
    check(EGifPutScreenDesc(out.get(), width, height, 8, alpha ? transparent : 0, map.get()));
    // Loop forever: the NETSCAPE2.0 application extension, sub-block 1 with a loop count of 0.
    const GifByteType loop[3] = {1, 0, 0};
    check(EGifPutExtensionLeader(out.get(), APPLICATION_EXT_FUNC_CODE));
    check(EGifPutExtensionBlock(out.get(), 11, "NETSCAPE2.0"));
    check(EGifPutExtensionBlock(out.get(), 3, loop));
    check(EGifPutExtensionTrailer(out.get()));

    GraphicsControlBlock control{};
    // Opaque frames after the first draw over the one before, so they carry only what changed.
    // Transparent ones clear their rectangle after they are shown; each then draws where it is opaque.
    control.DisposalMode = alpha ? DISPOSE_BACKGROUND : DISPOSE_DO_NOT;
    control.UserInputFlag = false;
    control.DelayTime = std::clamp(int(std::lround(100.0 / fps)), 2, 65535);
    control.TransparentColor = alpha ? transparent : NO_TRANSPARENT_COLOR;
    GifByteType controlBytes[4];
    const std::size_t controlSize = EGifGCBToExtension(&control, controlBytes);

    const std::size_t pixels = std::size_t(width) * std::size_t(height);
    std::vector<GifByteType> previous(pixels), current(pixels);
    for (std::size_t f = 0; f < gif.frames.size(); ++f) {
        mapFrame(gif.frames[f], gif.colours, quantised, alpha, transparent, current);
        gif.frames[f] = core::Image();
        Rect r{0, 0, width, height};
        if (f > 0) r = alpha ? opaque(current, transparent, width, height) : changed(previous, current, width, height);
        check(EGifPutExtension(out.get(), GRAPHICS_EXT_FUNC_CODE, int(controlSize), controlBytes));
        check(EGifPutImageDesc(out.get(), r.left, r.top, r.width, r.height, false, nullptr));
        for (int y = r.top; y < r.top + r.height; ++y)
            check(EGifPutLine(out.get(), current.data() + std::size_t(y) * std::size_t(width) + std::size_t(r.left),
                              r.width));
        std::swap(previous, current);
    }
    if (EGifCloseFile(out.release(), &error) == GIF_ERROR) throw failed(error);
}

// ---- WebP --------------------------------------------------------------------------------------

struct AnimEncoderDeleter {
    void operator()(WebPAnimEncoder* encoder) const { WebPAnimEncoderDelete(encoder); }
};

// A WebPPicture, freed however its frame ends.
class Picture {
public:
    Picture() {
        if (!WebPPictureInit(&mPicture)) throw std::runtime_error("libwebp's version does not match its header");
    }
    ~Picture() { WebPPictureFree(&mPicture); }
    Picture(const Picture&) = delete;
    Picture& operator=(const Picture&) = delete;
    WebPPicture* get() { return &mPicture; }

private:
    WebPPicture mPicture{};
};

// WebPData, freed however the file's writing ends.
class Bytes {
public:
    Bytes() { WebPDataInit(&mData); }
    ~Bytes() { WebPDataClear(&mData); }
    Bytes(const Bytes&) = delete;
    Bytes& operator=(const Bytes&) = delete;
    WebPData* get() { return &mData; }

private:
    WebPData mData{};
};

// Lossless (quality is the effort spent, not a loss) at libwebp's fastest method. For the
// benchmark's turntable (bench/AnimationBench.cpp: 36 frames of 800 x 600, two cores, medians of
// runs that varied by a fifth) method 0 took about 0.6 s for 4.29 MB at quality 0, 0.65 s for
// 4.16 MB at 25 and 0.95 s for 3.96 MB at 50; method 1, 1.9 to 2.6 s for 3.48 MB at quality 0.
// Quality 25 buys 3 % for a little time; past it each percent costs far more. libwebp's animation
// encoder encodes each frame's changed rectangle both over the frame before and cleared, and keeps
// the smaller; forcing key frames (kmax 1, whole frames once each) was slower, 1.2 to 1.6 s.
constexpr int WEBP_METHOD = 0;
constexpr float WEBP_QUALITY = 25;

std::string webpError(WebPAnimEncoder* encoder) {
    const char* text = WebPAnimEncoderGetError(encoder);
    return text && *text ? text : "libwebp failed";
}

}  // namespace

std::optional<AnimationFormat> animationFormatFromPath(const std::filesystem::path& path) {
    const std::string extension = core::lowerExtension(path.filename().string());
    if (extension == ".gif") return AnimationFormat::Gif;
    if (extension == ".webp") return AnimationFormat::WebP;
    return std::nullopt;
}

struct AnimationWriter::Gif : GifFrames {};

struct AnimationWriter::Webp {
    std::unique_ptr<WebPAnimEncoder, AnimEncoderDeleter> encoder;
    WebPConfig config{};
};

AnimationWriter::AnimationWriter(std::filesystem::path path, AnimationFormat format, int width, int height, double fps,
                                 bool alpha)
    : mPath(std::move(path)), mWidth(width), mHeight(height), mFps(fps), mAlpha(alpha) {
    if (width < 1 || height < 1)
        throw std::invalid_argument(cannotWrite(mPath) + "an animation cannot be " + sizeText(width, height) +
                                    " pixels");
    if (!(fps >= 0.01 && fps <= 1000))
        throw std::invalid_argument(cannotWrite(mPath) + "the frame rate must be from 0.01 to 1000 fps, not " +
                                    fpsText(fps));
    const bool gif = format == AnimationFormat::Gif;
    const int limit = gif ? 65535 : WEBP_MAX_DIMENSION;
    if (width > limit || height > limit)
        throw std::runtime_error(cannotWrite(mPath) + (gif ? "GIF" : "WebP") + " frames are at most " +
                                 sizeText(limit, limit) + " pixels, not " + sizeText(width, height));
    checkWritable(mPath);
    if (gif) {
        mGif = std::make_unique<Gif>();
        return;
    }
    mWebp = std::make_unique<Webp>();
    WebPAnimEncoderOptions options;
    if (!WebPAnimEncoderOptionsInit(&options) || !WebPConfigInit(&mWebp->config))
        throw std::runtime_error(cannotWrite(mPath) + "libwebp's version does not match its header");
    options.anim_params.loop_count = 0;  // forever
    options.anim_params.bgcolor = 0;     // transparent black
    options.allow_mixed = 0;
    mWebp->config.lossless = 1;
    mWebp->config.method = WEBP_METHOD;
    mWebp->config.quality = WEBP_QUALITY;
    mWebp->config.thread_level = 1;
    mWebp->encoder.reset(WebPAnimEncoderNew(width, height, &options));
    if (!mWebp->encoder) throw std::runtime_error(cannotWrite(mPath) + "libwebp could not start (out of memory?)");
}

AnimationWriter::~AnimationWriter() = default;
AnimationWriter::AnimationWriter(AnimationWriter&&) noexcept = default;
AnimationWriter& AnimationWriter::operator=(AnimationWriter&&) noexcept = default;

void AnimationWriter::add(const core::Image& frame) {
    if (mFinished || (!mGif && !mWebp)) throw std::logic_error(cannotWrite(mPath) + "a frame was added after finish()");
    const std::size_t pixels = std::size_t(mWidth) * std::size_t(mHeight);
    if (frame.width != mWidth || frame.height != mHeight || frame.pixels.size() != pixels * 4)
        throw std::invalid_argument(cannotWrite(mPath) + "frame " + std::to_string(mFrames + 1) + " is " +
                                    sizeText(frame.width, frame.height) + " pixels, the animation " +
                                    sizeText(mWidth, mHeight));
    try {
        if (mGif) {
            mGif->colours.add(frame.pixels.data(), pixels, mAlpha);
            mGif->frames.push_back(frame);
        } else {
            const double start = std::round(mFrames * 1000.0 / mFps);
            if (start > INT_MAX - 2000000) throw std::runtime_error(cannotWrite(mPath) + "too many frames for WebP");
            Picture picture;
            WebPPicture* p = picture.get();
            p->use_argb = 1;
            p->width = mWidth;
            p->height = mHeight;
            // Without alpha, RGBX: every alpha becomes 255.
            const int imported = mAlpha ? WebPPictureImportRGBA(p, frame.pixels.data(), mWidth * 4)
                                        : WebPPictureImportRGBX(p, frame.pixels.data(), mWidth * 4);
            if (!imported) throw std::bad_alloc();
            if (!WebPAnimEncoderAdd(mWebp->encoder.get(), p, int(start), &mWebp->config))
                throw std::runtime_error(cannotWrite(mPath) + webpError(mWebp->encoder.get()));
        }
    } catch (const std::bad_alloc&) {
        throw std::runtime_error(cannotWrite(mPath) + "not enough memory for frame " + std::to_string(mFrames + 1));
    }
    ++mFrames;
}

void AnimationWriter::finish() {
    if (mFinished || (!mGif && !mWebp)) throw std::logic_error(cannotWrite(mPath) + "finish() was called twice");
    mFinished = true;
    // Whatever happens, the frames and encoders go when this returns.
    const std::unique_ptr<Gif> gif = std::move(mGif);
    const std::unique_ptr<Webp> webp = std::move(mWebp);
    if (mFrames == 0) throw std::runtime_error(cannotWrite(mPath) + "the animation has no frames");
    try {
        if (gif) {
            writeFileAtomically(mPath,
                                [&](std::FILE* file) { writeGif(file, mPath, *gif, mWidth, mHeight, mFps, mAlpha); });
            return;
        }
        WebPAnimEncoder* encoder = webp->encoder.get();
        if (!WebPAnimEncoderAdd(encoder, nullptr, int(std::round(mFrames * 1000.0 / mFps)), nullptr))
            throw std::runtime_error(cannotWrite(mPath) + webpError(encoder));
        Bytes bytes;
        if (!WebPAnimEncoderAssemble(encoder, bytes.get()))
            throw std::runtime_error(cannotWrite(mPath) + webpError(encoder));
        writeFileAtomically(mPath, [&](std::FILE* file) {
            if (std::fwrite(bytes.get()->bytes, 1, bytes.get()->size, file) != bytes.get()->size)
                throw std::runtime_error(cannotWrite(mPath) + writeFailureReason(errno ? errno : EIO, mPath));
        });
    } catch (const std::bad_alloc&) {
        throw std::runtime_error(cannotWrite(mPath) + "not enough memory");
    }
}

}  // namespace lightlab::io
