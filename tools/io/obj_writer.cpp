// OBJ text writer (see obj_writer.h): a fixed-size char buffer filled with std::to_chars.
#include "obj_writer.h"

#include <cassert>
#include <charconv>
#include <ostream>

namespace hamstrip::io
{
namespace
{

// Appends to a growing block and hands full blocks to a sink, so that the same code builds one
// string or streams without holding the whole text.
template <typename Sink> class Emitter
{
  public:
    explicit Emitter(Sink& sink) : sink_(sink) { block_.reserve(block_size + 256); }
    ~Emitter() = default;
    Emitter(const Emitter&) = delete;
    Emitter& operator=(const Emitter&) = delete;

    void text(std::string_view s)
    {
        block_.append(s);
        spill();
    }
    void number(double v)
    {
        char buf[32];
        auto r = std::to_chars(buf, buf + sizeof buf, v); // shortest round-trip form
        assert(r.ec == std::errc());
        block_.append(buf, r.ptr);
    }
    void number(uint64_t v)
    {
        char buf[24];
        auto r = std::to_chars(buf, buf + sizeof buf, v);
        block_.append(buf, r.ptr);
    }
    void ch(char c) { block_.push_back(c); }
    void end_line()
    {
        block_.push_back('\n');
        spill();
    }
    void flush()
    {
        if (!block_.empty()) sink_(block_);
        block_.clear();
    }

  private:
    static constexpr size_t block_size = size_t(1) << 20;
    void spill()
    {
        if (block_.size() >= block_size) flush();
    }
    Sink& sink_;
    std::string block_;
};

template <typename Sink>
void emit_obj(Sink& sink, std::span<const double> positions, std::span<const uint32_t> face_sizes,
              std::span<const uint32_t> indices, uint32_t fixed_size, std::string_view comment)
{
    assert(positions.size() % 3 == 0);
    Emitter<Sink> e(sink);
    while (!comment.empty())
    {
        size_t nl = comment.find('\n');
        e.text("# ");
        e.text(comment.substr(0, nl));
        e.end_line();
        comment = nl == std::string_view::npos ? std::string_view() : comment.substr(nl + 1);
    }
    for (size_t v = 0; v + 2 < positions.size(); v += 3)
    {
        e.text("v ");
        e.number(positions[v]);
        e.ch(' ');
        e.number(positions[v + 1]);
        e.ch(' ');
        e.number(positions[v + 2]);
        e.end_line();
    }
    size_t k = 0;
    auto face = [&](uint32_t n)
    {
        e.ch('f');
        for (uint32_t j = 0; j < n; ++j)
        {
            e.ch(' ');
            e.number(uint64_t(indices[k++]) + 1);
        }
        e.end_line();
    };
    if (face_sizes.empty())
    {
        assert(fixed_size > 0 && indices.size() % fixed_size == 0);
        if (fixed_size > 0)
            while (k + fixed_size <= indices.size())
                face(fixed_size);
    }
    else
        for (uint32_t n : face_sizes)
        {
            assert(k + n <= indices.size());
            face(n);
        }
    assert(k == indices.size());
    e.flush();
}

} // namespace

std::string obj_text(std::span<const double> positions, std::span<const uint32_t> face_sizes,
                     std::span<const uint32_t> indices, uint32_t fixed_size, std::string_view comment)
{
    std::string out;
    // About 30 bytes per vertex line and 8 per index: one allocation in the common case.
    out.reserve(positions.size() * 10 + indices.size() * 8 + face_sizes.size() * 3 + comment.size() + 16);
    auto sink = [&out](const std::string& block) { out += block; };
    emit_obj(sink, positions, face_sizes, indices, fixed_size, comment);
    return out;
}

std::string obj_text(const PolyMesh& mesh, std::string_view comment)
{
    return obj_text(mesh.positions, mesh.face_sizes, mesh.indices, 0, comment);
}

bool write_obj(std::ostream& out, std::span<const double> positions, std::span<const uint32_t> face_sizes,
               std::span<const uint32_t> indices, uint32_t fixed_size, std::string_view comment)
{
    auto sink = [&out](const std::string& block) { out.write(block.data(), std::streamsize(block.size())); };
    emit_obj(sink, positions, face_sizes, indices, fixed_size, comment);
    return out.good();
}

} // namespace hamstrip::io
