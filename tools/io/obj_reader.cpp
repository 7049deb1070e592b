// One-pass OBJ reader (see obj_reader.h): lines split with memchr, numbers parsed in place.
//
// What is refused, and why (the rules of the pre-scan that guarded OpenMesh, which silently
// dropped or shifted such elements; they stay because every one of them changes the mesh):
// a "v" line without 3 numbers (it would shift every later index), a non-finite or out-of-range
// coordinate, a face reference that is not an integer, is 0, points before the first vertex or
// past the last one, a face of fewer than 3 vertices, a face repeating a vertex, and a number
// after '#' on a face line (readers disagree on whether it is a vertex). The same holds for
// texture coordinates ("vt" lines, the middle of "v/vt/vn"). Normals and every other statement
// are skipped. Element counts are bounded by 2^32 - 2 (the core's indices), arrays by the file.
#include "obj_reader.h"

#include "big_buffers.h"
#include "text_scan.h"

#include <cstring>

namespace hamstrip::io::detail
{
namespace
{

constexpr uint64_t max_count = 0xfffffffeu; // the core indexes with uint32 (invalid_index reserved)

std::string fail_at(uint64_t line, const std::string& problem)
{
    return at_line(line) + problem;
}

// Repeated vertex in a face. Small faces are checked pairwise; large ones through a sorted copy.
bool find_repeat(const std::vector<int64_t>& v, int64_t& repeated)
{
    if (v.size() <= 16)
    {
        for (size_t i = 0; i < v.size(); ++i)
            for (size_t j = i + 1; j < v.size(); ++j)
                if (v[i] == v[j])
                {
                    repeated = v[i];
                    return true;
                }
        return false;
    }
    std::vector<int64_t> s = v;
    std::sort(s.begin(), s.end());
    auto it = std::adjacent_find(s.begin(), s.end());
    if (it == s.end()) return false;
    repeated = *it;
    return true;
}

// References past the elements defined so far (OBJ allows "v" lines after the faces using them),
// checked once the counts are final. Only an entry larger than every earlier one can be the first
// to fail, so the list stays short whatever the file.
struct Forward
{
    uint64_t line;
    int64_t value;
    std::string text; // the reference as written
};

void note_forward(std::vector<Forward>& forward, uint64_t line, int64_t value, std::string_view text)
{
    if (forward.empty() || value > forward.back().value) forward.push_back({line, value, std::string(text)});
}

const Forward* first_failing(const std::vector<Forward>& forward, uint64_t count)
{
    for (const Forward& f : forward)
        if (uint64_t(f.value) > count) return &f;
    return nullptr;
}

// One kind of reference of a face corner: vertices ("v") or texture coordinates ("vt").
struct RefKind
{
    const char* element; // "vertex", "texture coordinate"
    const char* plural;  // "vertices", "texture coordinates"
};
constexpr RefKind vertex_ref{"vertex", "vertices"};
constexpr RefKind uv_ref{"texture coordinate", "texture coordinates"};

// Resolves one reference against the count defined above it. Returns the problem, or "" with v
// set: 1-based, or int64 max for a reference beyond any count (it then fails against the count).
std::string resolve_ref(std::string_view ref, std::string_view tok, const RefKind& kind, uint64_t defined,
                        int64_t& v)
{
    const std::string kind_word = kind.element == vertex_ref.element ? "vertex" : "texture";
    bool overflow;
    if (!parse_int(ref, v, overflow)) return "bad " + kind_word + " reference " + quote(tok);
    if (overflow || v > int64_t(std::numeric_limits<int32_t>::max())) v = std::numeric_limits<int64_t>::max();
    if (v < -int64_t(std::numeric_limits<int32_t>::max()))
        return "relative " + kind_word + " reference " + quote(ref) + " points before the first " +
               kind.element + " (" + str(defined) + " " + (defined == 1 ? kind.element : kind.plural) +
               " are defined above it)";
    if (v == 0) return kind_word + " reference 0 (OBJ indices start at 1)";
    if (v < 0)
    {
        const int64_t resolved = int64_t(defined) + 1 + v;
        if (resolved < 1)
            return "relative " + kind_word + " reference " + str(v) + " points before the first " +
                   kind.element + " (" + str(defined) + " " + (defined == 1 ? kind.element : kind.plural) +
                   " are defined above it)";
        v = resolved;
    }
    return {};
}

// A run of at most 9 digits ending the reference: the common case, parsed without from_chars.
inline bool plain_index(const char*& q, const char* eol, int64_t& v)
{
    const char* b = q;
    uint64_t x = 0;
    while (q < eol && unsigned(*q - '0') < 10u)
        x = x * 10 + unsigned(*q++ - '0');
    v = int64_t(x);
    return q > b && q - b <= 9 && (q == eol || is_blank(*q) || *q == '/');
}

inline const char* skip_blanks(const char* q, const char* eol)
{
    while (q < eol && is_blank(*q))
        ++q;
    return q;
}

inline const char* token_end(const char* q, const char* eol)
{
    while (q < eol && !is_blank(*q))
        ++q;
    return q;
}

class Reader
{
  public:
    Reader(std::string_view text, ObjData& out) : s_(text), out_(out)
    {
        // Starting capacities from the file size: at least ~40 bytes per vertex line and ~8 per
        // face corner in real files; growth doubles from there (big_buffers.h, room_for).
        const size_t n = s_.size();
        reserve_huge(out_.mesh.positions, 3 * (n / 40) + 3);
        reserve_huge(out_.mesh.indices, n / 8 + 4);
        reserve_huge(out_.mesh.face_sizes, n / 40 + 1);
    }

    std::string run()
    {
        std::string error;
        if (has_nul(s_, error)) return error;
        const char* p = s_.data();
        const char* const end = p + s_.size();
        while (p < end)
        {
            const char* eol = static_cast<const char*>(std::memchr(p, '\n', size_t(end - p)));
            if (!eol) eol = end;
            ++line_;
            const char* q = skip_blanks(p, eol);
            p = eol < end ? eol + 1 : end;
            if (q == eol) continue;
            const char* kw = q;
            q = token_end(q, eol);
            const size_t kwlen = size_t(q - kw);
            if (kwlen == 1 && kw[0] == 'v')
                error = vertex(q, eol);
            else if (kwlen == 1 && kw[0] == 'f')
                error = face(q, eol);
            else if (kwlen == 2 && kw[0] == 'v' && kw[1] == 't')
                error = texcoord(q, eol);
            else if (kwlen == 6 && std::memcmp(kw, "mtllib", 6) == 0)
                reference(q, eol);
            if (!error.empty()) return fail_at(line_, error);
        }
        return finish();
    }

  private:
    std::string vertex(const char* q, const char* eol)
    {
        ++nv_;
        std::vector<double>& pos = out_.mesh.positions;
        room_for(pos, 3);
        for (int c = 0; c < 3; ++c)
        {
            q = skip_blanks(q, eol);
            if (q == eol || *q == '#') return "vertex " + str(nv_) + " has fewer than 3 coordinates";
            double x;
            if (*q != '+')
            {
                auto [r, ec] = std::from_chars(q, eol, x);
                if (ec == std::errc() && (r == eol || is_blank(*r)) && std::isfinite(x))
                {
                    pos.push_back(x);
                    q = r;
                    continue;
                }
            }
            const char* te = token_end(q, eol);
            const std::string_view tok(q, size_t(te - q));
            const Num n = parse_coord(tok, x, Range::float64);
            if (n != Num::ok) return "vertex " + str(nv_) + ": " + coord_problem(n, tok, Range::float64);
            pos.push_back(x);
            q = te;
        }
        if (nv_ > max_count) return "more than " + str(max_count) + " vertices";
        return {};
    }

    // "vt u [v [w]]": u and v kept, w (3D textures) dropped.
    std::string texcoord(const char* q, const char* eol)
    {
        ++nvt_;
        double uv[2] = {0, 0};
        for (int c = 0; c < 3; ++c)
        {
            q = skip_blanks(q, eol);
            if (q == eol || *q == '#')
            {
                if (c == 0) return "texture coordinate " + str(nvt_) + " has no coordinates";
                break;
            }
            const char* te = token_end(q, eol);
            const std::string_view tok(q, size_t(te - q));
            double x;
            const Num n = parse_coord(tok, x, Range::float64);
            if (n != Num::ok)
                return "texture coordinate " + str(nvt_) + ": " + coord_problem(n, tok, Range::float64);
            if (c < 2) uv[c] = x;
            q = te;
        }
        if (nvt_ > max_count) return "more than " + str(max_count) + " texture coordinates";
        room_for(out_.uvs, 2);
        out_.uvs.push_back(uv[0]);
        out_.uvs.push_back(uv[1]);
        return {};
    }

    // The rest of the line, trimmed, is one file name (spaces included), as OBJ writers mean it.
    void reference(const char* q, const char* eol)
    {
        q = skip_blanks(q, eol);
        const char* e = eol;
        while (e > q && is_blank(e[-1]))
            --e;
        out_.references.push_back({line_, std::string(q, size_t(e - q))});
    }

    std::string face(const char* q, const char* eol)
    {
        PolyMesh& m = out_.mesh;
        face_.clear();
        int64_t max_ref = 0, max_uv = 0;
        std::string_view max_text, max_uv_text;
        while (true)
        {
            q = skip_blanks(q, eol);
            if (q == eol) break;
            const char* t = q;
            if (*t == '#')
            {
                for (q = skip_blanks(token_end(q, eol), eol); q < eol;
                     q = skip_blanks(token_end(q, eol), eol))
                {
                    const std::string_view tok(q, size_t(token_end(q, eol) - q));
                    int64_t v;
                    bool overflow;
                    if (parse_int(tok.substr(0, tok.find('/')), v, overflow))
                        return "number " + quote(tok) +
                               " after '#' in a face line (readers disagree on whether it is a vertex)";
                }
                break;
            }
            int64_t v;
            const char* te;
            std::string_view ref;
            if (plain_index(q, eol, v))
            {
                ref = std::string_view(t, size_t(q - t));
                te = q < eol && *q == '/' ? token_end(q, eol) : q;
            }
            else
            {
                te = token_end(t, eol);
                const std::string_view tok(t, size_t(te - t));
                ref = tok.substr(0, tok.find('/'));
                q = t + ref.size();
                const std::string problem = resolve_ref(ref, tok, vertex_ref, nv_, v);
                if (!problem.empty()) return problem;
            }
            if (v == 0) return "vertex reference 0 (OBJ indices start at 1)";
            if (v > max_ref)
            {
                max_ref = v;
                max_text = ref;
            }
            // A reference beyond int32 gets a placeholder of its own, so that two of them are not
            // taken for a repeat; it fails against the vertex count at the end.
            face_.push_back(v == std::numeric_limits<int64_t>::max() ? -int64_t(face_.size()) - 1 : v);
            room_for(m.indices, 1);
            m.indices.push_back(v <= int64_t(max_count) + 1 ? uint32_t(v - 1) : uint32_t(max_count));

            // The texture part: "v/vt", "v/vt/vn"; "v//vn" names none.
            uint32_t uv = no_uv;
            if (q < te && *q == '/')
            {
                const char* u = q + 1;
                const char* ue = u;
                while (ue < te && *ue != '/')
                    ++ue;
                if (ue > u)
                {
                    int64_t w;
                    const std::string_view uref(u, size_t(ue - u));
                    const std::string problem =
                        resolve_ref(uref, std::string_view(t, size_t(te - t)), uv_ref, nvt_, w);
                    if (!problem.empty()) return problem;
                    if (w > max_uv)
                    {
                        max_uv = w;
                        max_uv_text = uref;
                    }
                    uv = w <= int64_t(max_count) + 1 ? uint32_t(w - 1) : uint32_t(max_count);
                }
            }
            if (uv != no_uv && !named_uv_)
            {
                named_uv_ = true;
                out_.uv_indices.assign(m.indices.size() - 1, no_uv); // the corners before this one
            }
            if (named_uv_)
            {
                room_for(out_.uv_indices, 1);
                out_.uv_indices.push_back(uv);
            }
            q = te;
        }
        if (face_.size() < 3)
            return "face with " + str(uint64_t(face_.size())) +
                   (face_.size() == 1 ? " vertex" : " vertices") + " (a face needs at least 3)";
        int64_t repeated;
        if (find_repeat(face_, repeated))
            return "face repeats vertex " + str(repeated) + " (a face names each vertex once)";
        if (uint64_t(max_ref) > nv_) note_forward(forward_, line_, max_ref, max_text);
        if (uint64_t(max_uv) > nvt_) note_forward(forward_uv_, line_, max_uv, max_uv_text);
        if (m.face_sizes.size() >= max_count) return "more than " + str(max_count) + " faces";
        room_for(m.face_sizes, 1);
        m.face_sizes.push_back(uint32_t(face_.size()));
        return {};
    }

    std::string finish()
    {
        const Forward* fv = first_failing(forward_, nv_);
        const Forward* fu = first_failing(forward_uv_, nvt_);
        if (fv && (!fu || fv->line <= fu->line))
            return fail_at(fv->line, "face refers to vertex " + fv->text + ", but the file has " + str(nv_) +
                                         (nv_ == 1 ? " vertex" : " vertices"));
        if (fu)
            return fail_at(fu->line, "face refers to texture coordinate " + fu->text + ", but the file has " +
                                         str(nvt_) +
                                         (nvt_ == 1 ? " texture coordinate" : " texture coordinates"));
        if (out_.mesh.face_sizes.empty()) return "no faces (nothing to read as a mesh)";
        if (out_.mesh.indices.size() > 0xffffffffu) return "too large for 32-bit indices";
        return {};
    }

    std::string_view s_;
    ObjData& out_;
    uint64_t line_ = 0, nv_ = 0, nvt_ = 0;
    bool named_uv_ = false;     // a corner has named a "vt": uv_indices has one entry per corner
    std::vector<int64_t> face_; // the current face's references, for the repeat test
    std::vector<Forward> forward_, forward_uv_;
};

} // namespace

std::string read_obj(std::string_view text, ObjData& out)
{
    out = ObjData();
    std::string error = Reader(text, out).run();
    if (!error.empty()) out = ObjData();
    return error;
}

} // namespace hamstrip::io::detail
