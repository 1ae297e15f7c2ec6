#include "io/Animation.h"

#include "core/Quantise.h"
#include "core/Text.h"
#include "core/Translate.h"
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

using core::ColourCells;
using core::Quantised;
using core::quantise;
using core::fill;
using core::rgbOf;
using core::tr;

// "cannot write 'PATH': WHY".
std::string cannotWrite(const std::filesystem::path& path, const std::string& why) {
    return fill(tr("cannot write %s: %s"), {core::quoted(path.string()), why});
}

std::string fpsText(double fps) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", fps);
    return text;
}

// The failures writeFileAtomically would meet at finish(), found before the caller renders a frame.
void checkWritable(const std::filesystem::path& path) {
    if (path.filename().empty()) throw std::runtime_error(cannotWrite(path, tr("the path names no file")));
    struct stat status {};
    if (stat(path.c_str(), &status) == 0 && S_ISDIR(status.st_mode))
        throw std::runtime_error(cannotWrite(path, writeFailureReason(EISDIR, path)));
    const std::filesystem::path folder = folderOf(path);
    int error = 0;
    if (stat(folder.c_str(), &status) != 0)
        error = errno;
    else if (!S_ISDIR(status.st_mode))
        error = ENOTDIR;
    else if (access(folder.c_str(), W_OK | X_OK) != 0)
        error = errno;
    if (error) throw std::runtime_error(cannotWrite(path, writeFailureReason(error, path)));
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
// The format's unit of time in milliseconds and the shortest frame in it.
int unitMs(AnimationFormat format) { return format == AnimationFormat::Gif ? 10 : 1; }
int shortest(AnimationFormat format) { return format == AnimationFormat::Gif ? 2 : 1; }
}  // namespace

std::vector<int> frameDurations(AnimationFormat format, double fps, std::size_t frames) {
    const double units = 1000.0 / unitMs(format) / fps;  // a frame's length in the format's units
    std::vector<int> out(frames);
    for (std::size_t i = 0; i < frames; ++i) {
        const double d = std::round(double(i + 1) * units) - std::round(double(i) * units);
        out[i] = int(std::clamp(d, double(shortest(format)), 65535.0)) * unitMs(format);
    }
    return out;
}

std::string frameRateText(AnimationFormat format, double fps, std::size_t frames) {
    const std::vector<int> d = frameDurations(format, fps, std::max<std::size_t>(frames, 1));
    double total = 0.0;
    for (int ms : d) total += ms;
    const double real = double(d.size()) * 1000.0 / total;
    const auto [lo, hi] = std::minmax_element(d.begin(), d.end());
    const bool gif = format == AnimationFormat::Gif;
    const std::string text = fpsText(std::round(real * 1000.0) / 1000.0), asked = fpsText(fps);
    const std::string low = std::to_string(*lo), high = std::to_string(*hi);
    if (*lo == shortest(format) * unitMs(format) && 1000.0 / fps < *lo)
        return fill(gif ? tr("%s fps (%s asked: a GIF's frame lasts %s ms at least)")
                        : tr("%s fps (%s asked: a WebP's frame lasts %s ms at least)"),
                    {text, asked, low});
    if (*lo == *hi) return text + " fps";
    if (std::abs(real - fps) < 1e-6 * fps)
        return fill(gif ? tr("%s fps on average (frames of %s and %s ms: a GIF counts in hundredths of a second)")
                        : tr("%s fps on average (frames of %s and %s ms: WebP counts in milliseconds)"),
                    {text, low, high});
    return fill(gif ? tr("%s fps (%s asked; frames of %s and %s ms: a GIF counts in hundredths of a second)")
                    : tr("%s fps (%s asked; frames of %s and %s ms: WebP counts in milliseconds)"),
                {text, asked, low, high});
}

namespace {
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
            return std::runtime_error(cannotWrite(path, writeFailureReason(errno ? errno : EIO, path)));
        const char* text = GifErrorString(code);
        return std::runtime_error(
            cannotWrite(path, fill(tr("giflib failed: %s"), {text ? text : std::to_string(code)})));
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
    control.TransparentColor = alpha ? transparent : NO_TRANSPARENT_COLOR;
    const std::vector<int> durations = frameDurations(AnimationFormat::Gif, fps, gif.frames.size());

    const std::size_t pixels = std::size_t(width) * std::size_t(height);
    std::vector<GifByteType> previous(pixels), current(pixels);
    for (std::size_t f = 0; f < gif.frames.size(); ++f) {
        mapFrame(gif.frames[f], gif.colours, quantised, alpha, transparent, current);
        gif.frames[f] = core::Image();
        Rect r{0, 0, width, height};
        if (f > 0) r = alpha ? opaque(current, transparent, width, height) : changed(previous, current, width, height);
        control.DelayTime = durations[f] / 10;
        GifByteType controlBytes[4];
        const std::size_t controlSize = EGifGCBToExtension(&control, controlBytes);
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
        if (!WebPPictureInit(&mPicture)) throw std::runtime_error(tr("libwebp's version does not match its header"));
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
    return text && *text ? std::string(text) : tr("libwebp failed");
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
        throw std::invalid_argument(cannotWrite(mPath, fill(tr("an animation cannot be %s x %s pixels"),
                                                            {std::to_string(width), std::to_string(height)})));
    if (!(fps >= 0.01 && fps <= 1000))
        throw std::invalid_argument(
            cannotWrite(mPath, fill(tr("the frame rate must be from 0.01 to 1000 fps, not %s"), {fpsText(fps)})));
    const bool gif = format == AnimationFormat::Gif;
    const int limit = gif ? 65535 : WEBP_MAX_DIMENSION;
    if (width > limit || height > limit)
        throw std::runtime_error(cannotWrite(
            mPath, fill(gif ? tr("GIF frames are at most %s x %s pixels, not %s x %s")
                            : tr("WebP frames are at most %s x %s pixels, not %s x %s"),
                        {std::to_string(limit), std::to_string(limit), std::to_string(width), std::to_string(height)})));
    checkWritable(mPath);
    if (gif) {
        mGif = std::make_unique<Gif>();
        return;
    }
    mWebp = std::make_unique<Webp>();
    WebPAnimEncoderOptions options;
    if (!WebPAnimEncoderOptionsInit(&options) || !WebPConfigInit(&mWebp->config))
        throw std::runtime_error(cannotWrite(mPath, tr("libwebp's version does not match its header")));
    options.anim_params.loop_count = 0;  // forever
    options.anim_params.bgcolor = 0;     // transparent black
    options.allow_mixed = 0;
    mWebp->config.lossless = 1;
    mWebp->config.method = WEBP_METHOD;
    mWebp->config.quality = WEBP_QUALITY;
    mWebp->config.thread_level = 1;
    mWebp->encoder.reset(WebPAnimEncoderNew(width, height, &options));
    if (!mWebp->encoder) throw std::runtime_error(cannotWrite(mPath, tr("libwebp could not start (out of memory?)")));
}

AnimationWriter::~AnimationWriter() = default;
AnimationWriter::AnimationWriter(AnimationWriter&&) noexcept = default;
AnimationWriter& AnimationWriter::operator=(AnimationWriter&&) noexcept = default;

void AnimationWriter::add(const core::Image& frame) {
    if (mFinished || (!mGif && !mWebp)) throw std::logic_error(cannotWrite(mPath, tr("a frame was added after finish()")));
    const std::size_t pixels = std::size_t(mWidth) * std::size_t(mHeight);
    if (frame.width != mWidth || frame.height != mHeight || frame.pixels.size() != pixels * 4)
        throw std::invalid_argument(cannotWrite(
            mPath, fill(tr("frame %s is %s x %s pixels, the animation %s x %s"),
                        {std::to_string(mFrames + 1), std::to_string(frame.width), std::to_string(frame.height),
                         std::to_string(mWidth), std::to_string(mHeight)})));
    try {
        if (mGif) {
            mGif->colours.add(frame.pixels.data(), pixels, mAlpha);
            mGif->frames.push_back(frame);
        } else {
            const double start = std::round(mFrames * 1000.0 / mFps);
            if (start > INT_MAX - 2000000) throw std::runtime_error(cannotWrite(mPath, tr("too many frames for WebP")));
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
                throw std::runtime_error(cannotWrite(mPath, webpError(mWebp->encoder.get())));
        }
    } catch (const std::bad_alloc&) {
        throw std::runtime_error(
            cannotWrite(mPath, fill(tr("not enough memory for frame %s"), {std::to_string(mFrames + 1)})));
    }
    ++mFrames;
}

void AnimationWriter::finish() {
    if (mFinished || (!mGif && !mWebp)) throw std::logic_error(cannotWrite(mPath, tr("finish() was called twice")));
    mFinished = true;
    // Whatever happens, the frames and encoders go when this returns.
    const std::unique_ptr<Gif> gif = std::move(mGif);
    const std::unique_ptr<Webp> webp = std::move(mWebp);
    if (mFrames == 0) throw std::runtime_error(cannotWrite(mPath, tr("the animation has no frames")));
    try {
        if (gif) {
            writeFileAtomically(mPath,
                                [&](std::FILE* file) { writeGif(file, mPath, *gif, mWidth, mHeight, mFps, mAlpha); });
            return;
        }
        WebPAnimEncoder* encoder = webp->encoder.get();
        if (!WebPAnimEncoderAdd(encoder, nullptr, int(std::round(mFrames * 1000.0 / mFps)), nullptr))
            throw std::runtime_error(cannotWrite(mPath, webpError(encoder)));
        Bytes bytes;
        if (!WebPAnimEncoderAssemble(encoder, bytes.get()))
            throw std::runtime_error(cannotWrite(mPath, webpError(encoder)));
        writeFileAtomically(mPath, [&](std::FILE* file) {
            if (std::fwrite(bytes.get()->bytes, 1, bytes.get()->size, file) != bytes.get()->size)
                throw std::runtime_error(cannotWrite(mPath, writeFailureReason(errno ? errno : EIO, mPath)));
        });
    } catch (const std::bad_alloc&) {
        throw std::runtime_error(cannotWrite(mPath, tr("not enough memory")));
    }
}

}  // namespace lightlab::io
