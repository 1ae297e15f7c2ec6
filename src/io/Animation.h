#pragma once
// Turntable animations: same-size RGBA frames (core::Image) written as an animation that loops
// forever, the format chosen by the file's extension:
//   .gif   GIF89a through giflib, with the NETSCAPE2.0 loop extension (loop count 0). One global
//          palette of 256 colours for the whole animation, so that a colour stays the same from
//          frame to frame: it can only be built once every frame is known, so the writer keeps the
//          frames in memory until finish() (36 frames of 800 x 600 take 69 MB). Colours are
//          quantised by a variance-minimising median cut over every frame's colours refined by
//          k-means, then mapped to their nearest palette colour, without dithering (dithering
//          makes the noise change from frame to frame). Where the frames hold at most 256 colours
//          (255 with alpha) they are kept exactly. Expected error, a channel's difference in
//          levels of 255: for a render (bench/AnimationBench.cpp: a striped, shaded sphere on
//          black, 116 000 colours over 36 frames) 2 on average over the sphere, at most 7 for 99 %
//          of its pixels and 20 at worst, in a few rare colours; 0.8 over the whole frame.
//          A two-dimensional gradient of 6144 colours: 1.6 on average, at most 8. Far more colours
//          than that (every hue at every brightness) cost more: 7 on average.
//          A frame's delay is whole centiseconds: frame i starts at round(i * 100 / fps) cs, so
//          25 fps is 4 cs a frame, and 24 fps alternates 4 and 5 cs (24 fps on average over 6
//          frames); each at least 2 cs (browsers slow 0 and 1 down to 10): above 50 fps, 50. Opaque frames after the first store only the rectangle that
//          changed (disposal "do not dispose"). With alpha, pixels of alpha < 128 are transparent
//          (one palette index is kept for them, the Graphic Control Extension's transparent
//          colour) and the others opaque; each frame clears itself away ("restore to
//          background") so that frames do not pile up.
//   .webp  libwebp's animation encoder, lossless (every pixel exact), with alpha where asked for
//          (else every alpha is written as 255). Frames are encoded as they are added. Frame i
//          starts at round(i * 1000 / fps) ms, so 24 fps has frames of 42 and 41 ms that keep the
//          whole exact. libwebp merges a frame identical to the one before it into that one (shown
//          twice as long), so a still scene has fewer frames than were added: left with one, the
//          file is a still WebP picture.
// Writes are atomic (io/AtomicFile.h): the file appears whole at finish() or not at all.
#include "core/Image.h"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace lightlab::io {

enum class AnimationFormat { Gif, WebP };

// ".gif" or ".webp", from the file name's last dot (case-insensitive: "spin.GIF", a bare ".gif"
// too), or nothing ("spin.png", "spin").
std::optional<AnimationFormat> animationFormatFromPath(const std::filesystem::path& path);

// How long each of `frames` frames lasts in a file of this format at `fps`, in milliseconds (see
// above: a GIF's in whole hundredths of a second, at least 2).
std::vector<int> frameDurations(AnimationFormat format, double fps, std::size_t frames);
// The rate such a file really has, in words: "25 fps", "24 fps on average (frames of 40 and 50
// ms: a GIF counts in hundredths of a second)", "50 fps (60 asked: a GIF's frame lasts 20 ms at
// least)".
std::string frameRateText(AnimationFormat format, double fps, std::size_t frames);

// Writes frames one at a time: frames are handed over as they are rendered, so that the caller
// can print progress; finish() writes the file atomically (whole or not at all; a writer
// destroyed without finish() leaves no file). Failures throw std::runtime_error naming the file;
// misuse (a frame of another size, fps out of range) throws std::invalid_argument, and add() or
// finish() after finish() std::logic_error.
class AnimationWriter {
public:
    // width and height at least 1 (and at most 65535 for GIF, 16383 for WebP: a larger size throws
    // std::runtime_error); fps in [0.01, 1000]. Throws std::runtime_error at once where the file's
    // folder cannot be written, so that a caller learns of it before rendering any frame.
    AnimationWriter(std::filesystem::path path, AnimationFormat format, int width, int height, double fps, bool alpha);
    ~AnimationWriter();
    AnimationWriter(AnimationWriter&&) noexcept;
    AnimationWriter& operator=(AnimationWriter&&) noexcept;
    AnimationWriter(const AnimationWriter&) = delete;
    AnimationWriter& operator=(const AnimationWriter&) = delete;

    void add(const core::Image& frame);  // same size as given; throws std::invalid_argument otherwise
    void finish();                       // encodes/flushes and renames into place

    int frames() const { return mFrames; }  // added so far

private:
    struct Gif;   // Animation.cpp: the frames kept and their colours counted
    struct Webp;  // Animation.cpp: libwebp's encoder
    std::filesystem::path mPath;
    int mWidth;
    int mHeight;
    double mFps;
    bool mAlpha;
    int mFrames = 0;
    bool mFinished = false;
    std::unique_ptr<Gif> mGif;
    std::unique_ptr<Webp> mWebp;
};

}  // namespace lightlab::io
