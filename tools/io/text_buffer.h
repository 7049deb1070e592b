// Text output in blocks: std::to_chars straight into a 256 KiB buffer that is handed on when full.
//
// The writers (obj_writer.h, strip_file.h) format every number in place, with no iostream and
// no allocation per number, and give the blocks to a sink: a file being written, a stream, or a
// std::string that collects the whole text. A block stays in the caches while it fills, so the
// cost of a sink is one copy (or one write call) per 256 KiB.
#pragma once

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

namespace hamstrip::io
{

// Receives the text block by block, in order; returns false to stop the writer (a failed write).
using TextSink = std::function<bool(std::string_view block)>;

namespace detail
{

// Longest std::to_chars output: a double in shortest round-trip form is at most 24 characters
// ("-2.2250738585072014e-308"), a uint64 20.
constexpr size_t max_double_chars = 24;
constexpr size_t max_uint_chars = 20;

inline char* put_double(char* p, double v)
{
    return std::to_chars(p, p + max_double_chars, v).ptr;
}
inline char* put_uint(char* p, uint64_t v)
{
    return std::to_chars(p, p + max_uint_chars, v).ptr;
}
inline char* put_text(char* p, std::string_view s)
{
    std::memcpy(p, s.data(), s.size());
    return p + s.size();
}

class TextWriter
{
  public:
    static constexpr size_t block_size = size_t(1) << 18;
    static constexpr size_t max_room = block_size / 4; // the most one room() call may ask for

    explicit TextWriter(const TextSink& sink) : sink_(sink), buf_(new char[block_size]), p_(buf_.get()) {}
    TextWriter(const TextWriter&) = delete;
    TextWriter& operator=(const TextWriter&) = delete;

    // A pointer to at least n <= max_room writable bytes; hand back the end with done().
    char* room(size_t n)
    {
        if (size_t(buf_.get() + block_size - p_) < n) flush();
        return p_;
    }
    void done(char* end) { p_ = end; }

    void text(std::string_view s)
    {
        while (!s.empty())
        {
            const size_t n = std::min(s.size(), max_room);
            char* q = room(n);
            std::memcpy(q, s.data(), n);
            done(q + n);
            s.remove_prefix(n);
        }
    }

    // Hands the partial block on. False once the sink has refused a block (later text is dropped).
    bool flush()
    {
        if (ok_ && p_ > buf_.get()) ok_ = sink_(std::string_view(buf_.get(), size_t(p_ - buf_.get())));
        p_ = buf_.get();
        return ok_;
    }
    bool ok() const { return ok_; }

  private:
    const TextSink& sink_;
    std::unique_ptr<char[]> buf_;
    char* p_;
    bool ok_ = true;
};

// A sink appending to a string, which is first given room for `bound` more bytes on huge pages
// (big_buffers.h), so that it never reallocates while the text is written.
TextSink appending_to(std::string& out, size_t bound);

} // namespace detail
} // namespace hamstrip::io
