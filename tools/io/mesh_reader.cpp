// Mesh file reader: the one-pass OBJ reader, and OpenMesh's readers behind a pre-scan guard and a
// raw importer of our own for the other formats.
//
// Flow: file checks (exists, regular, readable, non-empty, known extension) -> the whole file in
// memory -> OBJ: read_obj (obj_reader.cpp), done; others: the format's guard (mesh_guard.cpp) ->
// OpenMesh::IO::IOManager().read with RawImporter -> the importer's result compared with the
// guard's counts. OpenMesh names appear only in tools/io/.
#include "mesh_reader.h"

#include "big_buffers.h"
#include "mesh_guard.h"
#include "obj_reader.h"

#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/reader/OFFReader.hh>
#include <OpenMesh/Core/IO/reader/OMReader.hh>
#include <OpenMesh/Core/IO/reader/STLReader.hh>
#include <OpenMesh/Core/Mesh/BaseKernel.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <sstream>

namespace hamstrip::io
{
namespace
{

namespace om = OpenMesh;
using detail::GuardResult;
using detail::MeshFormat;

constexpr uint64_t max_count = 0xfffffffeu;

std::string str(uint64_t v)
{
    return std::to_string(v);
}

// ---------------------------------------------------------------------------------------------
// The importer: records exactly what OpenMesh's reader hands over, judges nothing on the way
// (indices are checked afterwards, when the vertex count is final: PLY and STL may interleave).
// ---------------------------------------------------------------------------------------------

class RawImporter;

// The OM reader insists on a BaseKernel (to hold custom properties it restores). This one sizes
// those properties by the importer's element counts and is thrown away with them.
class PropertySink final : public om::BaseKernel
{
  public:
    explicit PropertySink(const RawImporter& owner) : owner_(owner) {}
    size_t n_vertices() const override;
    size_t n_halfedges() const override;
    size_t n_edges() const override;
    size_t n_faces() const override;

  private:
    const RawImporter& owner_;
};

class RawImporter final : public om::IO::BaseImporter
{
  public:
    // cap bounds every element count (the file size): a reader gone astray cannot exhaust memory.
    explicit RawImporter(uint64_t cap) : cap_(cap), sink_(*this) {}

    std::vector<double> positions;
    std::vector<uint32_t> face_sizes;
    std::vector<uint32_t> indices; // as delivered; a negative handle shows up as >= 2^31
    bool overflow = false;

    // OM 2.x topology: edges as halfedge pairs 2e (from v0) and 2e+1 (from v1), next pointers,
    // one halfedge per face. resolve_halfedge_faces turns them into face vertex lists.
    std::vector<uint32_t> he_from;
    std::vector<int32_t> he_next;
    std::vector<int32_t> face_halfedge;

    size_t vertex_count() const { return positions.size() / 3; }
    size_t face_count() const { return face_sizes.size() + face_halfedge.size(); }

    void reserve_for(uint64_t vertices, uint64_t faces)
    {
        positions.reserve(size_t(std::min(vertices, cap_) * 3));
        face_sizes.reserve(size_t(std::min(faces, cap_)));
        indices.reserve(size_t(std::min(faces * 4, cap_)));
    }

    // Collects each face's vertices by walking next pointers from its halfedge, listing to-vertices
    // as OpenMesh's face-vertex circulator does (so an OM file written from an OBJ face (a,b,c,d)
    // reads back as (a,b,c,d)). Returns an error message, empty on success.
    std::string resolve_halfedge_faces()
    {
        const size_t nh = he_from.size();
        for (size_t f = 0; f < face_halfedge.size(); ++f)
        {
            const int32_t start = face_halfedge[f];
            int32_t h = start;
            uint32_t n = 0;
            do
            {
                if (h < 0 || size_t(h) >= nh || n >= nh)
                    return "face " + str(face_sizes.size()) + ": broken halfedge cycle in the file";
                indices.push_back(he_from[size_t(h) ^ 1u]); // to-vertex of h
                ++n;
                h = he_next[size_t(h)];
            } while (h != start);
            face_sizes.push_back(n);
        }
        face_halfedge.clear();
        return {};
    }

    // --- vertices ---
    om::VertexHandle add_vertex(const om::Vec3f& p) override { return push_vertex(p[0], p[1], p[2]); }
    om::VertexHandle add_vertex(const om::Vec3d& p) override { return push_vertex(p[0], p[1], p[2]); }
    om::VertexHandle add_vertex() override { return push_vertex(0, 0, 0); }
    void set_point(om::VertexHandle v, const om::Vec3f& p) override
    {
        if (v.idx() >= 0 && size_t(v.idx()) < vertex_count())
            for (size_t c = 0; c < 3; ++c)
                positions[size_t(v.idx()) * 3 + c] = double(p[c]);
    }

    // --- faces ---
    om::FaceHandle add_face(const VHandles& vs) override
    {
        if (face_count() >= cap_ || indices.size() + vs.size() > cap_)
        {
            overflow = true;
            return om::FaceHandle();
        }
        face_sizes.push_back(uint32_t(vs.size()));
        for (const om::VertexHandle& v : vs)
            indices.push_back(static_cast<uint32_t>(v.idx()));
        return om::FaceHandle(int(face_count() - 1));
    }
    om::FaceHandle add_face(om::HalfedgeHandle h) override
    {
        if (face_count() >= cap_)
        {
            overflow = true;
            return om::FaceHandle();
        }
        face_halfedge.push_back(h.idx());
        return om::FaceHandle(int(face_count() - 1));
    }
    om::HalfedgeHandle add_edge(om::VertexHandle v0, om::VertexHandle v1) override
    {
        if (he_from.size() + 2 > 2 * cap_)
        {
            overflow = true;
            return om::HalfedgeHandle();
        }
        he_from.push_back(static_cast<uint32_t>(v0.idx()));
        he_from.push_back(static_cast<uint32_t>(v1.idx()));
        he_next.push_back(-1);
        he_next.push_back(-1);
        return om::HalfedgeHandle(int(he_from.size() - 2));
    }
    void set_next(om::HalfedgeHandle h, om::HalfedgeHandle next) override
    {
        if (h.idx() >= 0 && size_t(h.idx()) < he_next.size()) he_next[size_t(h.idx())] = next.idx();
    }

    // --- everything else: attributes hamstrip does not use ---
    void set_face(om::HalfedgeHandle, om::FaceHandle) override {}
    void set_halfedge(om::VertexHandle, om::HalfedgeHandle) override {}
    void add_face_texcoords(om::FaceHandle, om::VertexHandle, const std::vector<om::Vec2f>&) override {}
    void add_face_texcoords(om::FaceHandle, om::VertexHandle, const std::vector<om::Vec3f>&) override {}
    void set_face_texindex(om::FaceHandle, int) override {}
    void set_normal(om::VertexHandle, const om::Vec3f&) override {}
    void set_normal(om::VertexHandle, const om::Vec3d&) override {}
    void set_color(om::VertexHandle, const om::Vec3uc&) override {}
    void set_color(om::VertexHandle, const om::Vec4uc&) override {}
    void set_color(om::VertexHandle, const om::Vec3f&) override {}
    void set_color(om::VertexHandle, const om::Vec4f&) override {}
    void set_texcoord(om::VertexHandle, const om::Vec2f&) override {}
    void set_texcoord(om::VertexHandle, const om::Vec3f&) override {}
    void set_texcoord(om::HalfedgeHandle, const om::Vec2f&) override {}
    void set_texcoord(om::HalfedgeHandle, const om::Vec3f&) override {}
    void set_status(om::VertexHandle, const om::Attributes::StatusInfo&) override {}
    void set_status(om::HalfedgeHandle, const om::Attributes::StatusInfo&) override {}
    void set_status(om::EdgeHandle, const om::Attributes::StatusInfo&) override {}
    void set_status(om::FaceHandle, const om::Attributes::StatusInfo&) override {}
    void set_color(om::EdgeHandle, const om::Vec3uc&) override {}
    void set_color(om::EdgeHandle, const om::Vec4uc&) override {}
    void set_color(om::EdgeHandle, const om::Vec3f&) override {}
    void set_color(om::EdgeHandle, const om::Vec4f&) override {}
    void set_normal(om::FaceHandle, const om::Vec3f&) override {}
    void set_normal(om::FaceHandle, const om::Vec3d&) override {}
    void set_color(om::FaceHandle, const om::Vec3uc&) override {}
    void set_color(om::FaceHandle, const om::Vec4uc&) override {}
    void set_color(om::FaceHandle, const om::Vec3f&) override {}
    void set_color(om::FaceHandle, const om::Vec4f&) override {}
    void request_face_texcoords2D() override {}
    void add_texture_information(int, std::string) override {}

    om::BaseKernel* kernel() override { return &sink_; }
    // Declared counts are not trusted: reserve_for, fed by the guard, does the reserving.
    void reserve(unsigned int, unsigned int, unsigned int) override {}
    size_t n_vertices() const override { return vertex_count(); }
    size_t n_faces() const override { return face_count(); }
    size_t n_edges() const override { return he_from.size() / 2; }

  private:
    om::VertexHandle push_vertex(double x, double y, double z)
    {
        if (vertex_count() >= cap_)
        {
            overflow = true;
            return om::VertexHandle();
        }
        positions.push_back(x);
        positions.push_back(y);
        positions.push_back(z);
        return om::VertexHandle(int(vertex_count() - 1));
    }

    uint64_t cap_;
    PropertySink sink_;
};

size_t PropertySink::n_vertices() const
{
    return owner_.vertex_count();
}
size_t PropertySink::n_halfedges() const
{
    return owner_.he_from.size();
}
size_t PropertySink::n_edges() const
{
    return owner_.he_from.size() / 2;
}
size_t PropertySink::n_faces() const
{
    return owner_.face_count();
}

// OpenMesh reports through its omerr/omlog/omout streams, by default to the console. They are
// connected once, for good, to taps of ours: while a read is in progress a tap keeps the text
// (capped: a reader gone astray can log without end), otherwise it forwards to the console the
// stream used before. (Connecting and disconnecting per read would leak: OpenMesh's mostream
// never frees a disconnected target.)
class LogTap final : public std::streambuf
{
  public:
    std::vector<std::ostream*> consoles;
    std::string* capture = nullptr;

  protected:
    int_type overflow(int_type c) override
    {
        if (!traits_type::eq_int_type(c, traits_type::eof()))
        {
            const char ch = traits_type::to_char_type(c);
            xsputn(&ch, 1);
        }
        return traits_type::not_eof(c);
    }
    std::streamsize xsputn(const char* text, std::streamsize n) override
    {
        if (capture)
        {
            constexpr size_t cap = 4096;
            if (capture->size() < cap) capture->append(text, std::min(size_t(n), cap - capture->size()));
        }
        else
            for (std::ostream* o : consoles)
                o->write(text, n);
        return n;
    }
};

class LogCapture
{
  public:
    LogCapture()
    {
        static Taps* taps = install(); // never destroyed: OpenMesh's streams may write at exit
        taps_ = taps;
        for (LogTap& t : taps_->buf)
            t.capture = &text_;
    }
    ~LogCapture()
    {
        for (size_t i = 0; i < 3; ++i)
        {
            stream(i).flush();
            taps_->buf[i].capture = nullptr;
        }
    }
    LogCapture(const LogCapture&) = delete;
    LogCapture& operator=(const LogCapture&) = delete;

    // The first non-empty line OpenMesh wrote during the read, or "".
    std::string first_line()
    {
        for (size_t i = 0; i < 3; ++i)
            stream(i).flush();
        std::istringstream in(text_);
        std::string line;
        while (std::getline(in, line))
        {
            while (!line.empty() && (line.back() == ' ' || line.back() == '\r'))
                line.pop_back();
            if (!line.empty()) return line;
        }
        return {};
    }

  private:
    struct Taps
    {
        LogTap buf[3];
        std::ostream out[3] = {std::ostream(&buf[0]), std::ostream(&buf[1]), std::ostream(&buf[2])};
    };
    static Taps* install()
    {
        Taps* t = new Taps;
        for (size_t i = 0; i < 3; ++i)
        {
            for (std::ostream* console : {&std::cerr, &std::clog, &std::cout})
                if (stream(i).disconnect(*console)) t->buf[i].consoles.push_back(console);
            stream(i).connect(t->out[i]);
        }
        return t;
    }
    static om::mostream& stream(size_t i) { return i == 0 ? ::omerr() : i == 1 ? ::omlog() : ::omout(); }

    Taps* taps_ = nullptr;
    std::string text_;
};

bool format_of(const std::string& filename, MeshFormat& format, std::string& ext)
{
    ext = std::filesystem::path(filename).extension().string();
    if (!ext.empty()) ext.erase(0, 1);
    for (char& c : ext)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    if (ext == "obj")
        format = MeshFormat::obj;
    else if (ext == "off")
        format = MeshFormat::off;
    else if (ext == "ply")
        format = MeshFormat::ply;
    else if (ext == "stl")
        format = MeshFormat::stl;
    else if (ext == "om")
        format = MeshFormat::om;
    else
        return false;
    return true;
}

// Points a message at a face: its line in a text file, else its number.
std::string face_place(const GuardResult& g, size_t f)
{
    if (f < g.face_lines.size()) return "line " + str(g.face_lines[f]) + ": face";
    return "face " + str(f);
}

// Compares OpenMesh's result with the guard's and checks what the core relies on.
std::string check_result(const GuardResult& g, const RawImporter& imp)
{
    const uint64_t nv = imp.vertex_count(), nf = imp.face_count();
    if (imp.overflow) return "OpenMesh delivered more elements than the file can hold";
    if (g.vertices_at_most ? nv > g.vertices : nv != g.vertices)
        return "OpenMesh read " + str(nv) + " vertices, but the file has " + str(g.vertices);
    const size_t known = std::min<size_t>(g.face_sizes.size(), imp.face_sizes.size());
    for (size_t f = 0; f < known; ++f)
        if (imp.face_sizes[f] != g.face_sizes[f])
            return face_place(g, f) + " has " + str(g.face_sizes[f]) + " vertices, but OpenMesh read " +
                   str(imp.face_sizes[f]) + " (refusing a silently altered face)";
    if (nf != g.faces)
        return "OpenMesh read " + str(nf) + " faces, but the file has " + str(g.faces) +
               (nf < g.faces ? " (refusing a silently dropped face)" : "");
    if (nf == 0) return "no faces (nothing to read as a mesh)";
    if (nv > max_count || imp.indices.size() > 0xffffffffu) return "too large for 32-bit indices";
    for (size_t v = 0; v < nv; ++v)
        for (size_t c = 0; c < 3; ++c)
            if (!std::isfinite(imp.positions[3 * v + c]))
                return "vertex " + str(v) + " has a non-finite coordinate";
    size_t k = 0;
    for (size_t f = 0; f < imp.face_sizes.size(); ++f)
    {
        if (imp.face_sizes[f] < 3)
            return face_place(g, f) + " has " + str(imp.face_sizes[f]) +
                   " vertices (a face needs at least 3)";
        for (uint32_t j = 0; j < imp.face_sizes[f]; ++j, ++k)
            if (imp.indices[k] >= nv)
            {
                int64_t idx = int64_t(int32_t(imp.indices[k])); // negative handles were stored as >= 2^31
                return face_place(g, f) + " refers to vertex " + std::to_string(idx) + ", but the file has " +
                       str(nv) + " vertices";
            }
    }
    return {};
}

std::mutex& openmesh_mutex()
{
    static std::mutex m;
    return m;
}

// Names the readers so that a static OpenMesh build registers them too (IOInstances.hh idea).
void register_readers()
{
    static const bool registered = []
    {
        om::IO::OFFReader();
        om::IO::STLReader();
        om::IO::OMReader();
        return true;
    }();
    (void)registered;
}

ReadResult read_mesh_impl(const std::string& filename)
{
    ReadResult out;
    auto failed = [&](const std::string& problem)
    {
        out.ok = false;
        out.message = filename + ": " + problem;
        out.mesh = {};
        out.uvs.clear();
        out.uv_indices.clear();
        return out;
    };

    std::error_code ec;
    const std::filesystem::file_status st = std::filesystem::status(filename, ec);
    if (ec || !std::filesystem::exists(st))
    {
        if (ec && ec != std::errc::no_such_file_or_directory)
            return failed("cannot access (" + ec.message() + ")");
        return failed("no such file");
    }
    if (std::filesystem::is_directory(st)) return failed("is a directory, not a mesh file");
    if (!std::filesystem::is_regular_file(st)) return failed("not a regular file");

    MeshFormat format{};
    std::string ext;
    if (!format_of(filename, format, ext))
        return failed(ext.empty()
                          ? "no file extension (expected .obj, .off, .ply, .stl or .om)"
                          : "unknown extension '." + ext + "' (expected .obj, .off, .ply, .stl or .om)");

    detail::FileBytes bytes;
    std::string error;
    if (!detail::read_file_bytes(filename, bytes, error)) return failed(error);
    if (bytes.size == 0) return failed("empty file");

    if (format == MeshFormat::obj)
    {
        detail::ObjData obj;
        error = detail::read_obj(bytes.view(), obj);
        bytes.release();
        if (!error.empty()) return failed(error);
        for (const detail::ObjData::Reference& ref : obj.references)
        {
            // The OBJ's directory (up to the last '/') + the name, as material readers resolve it.
            // Nothing here opens it, but a name that leads to a device, a FIFO or a directory
            // (../../dev/zero never ends) is refused, so that no later reader of the materials
            // follows it.
            const std::string target = filename.substr(0, filename.rfind('/') + 1) + ref.name;
            std::error_code rec;
            const auto rs = std::filesystem::status(target, rec);
            if (!rec && std::filesystem::exists(rs) && !std::filesystem::is_regular_file(rs))
                return failed("line " + str(ref.line) + ": mtllib '" + ref.name +
                              "' is not a regular file (a material library must be one)");
        }
        out.ok = true;
        out.mesh = std::move(obj.mesh);
        out.uvs = std::move(obj.uvs);
        out.uv_indices = std::move(obj.uv_indices);
        return out;
    }

    if (format == MeshFormat::ply)
    {
        // One pass too: the walk that guarded OpenMesh's PLY reader builds the mesh itself.
        GuardResult g = detail::read_ply(bytes.view(), &out.mesh);
        bytes.release();
        if (!g.error.empty()) return failed(g.error);
        out.mesh.face_sizes = std::move(g.face_sizes);
        if (out.mesh.face_sizes.empty()) return failed("no faces (nothing to read as a mesh)");
        out.ok = true;
        return out;
    }

    GuardResult g = detail::guard(format, bytes.view());
    if (!g.error.empty()) return failed(g.error);

    RawImporter imp(uint64_t(bytes.size) + 16);
    imp.reserve_for(g.vertices, g.faces);
    bytes.release();

    bool read_ok;
    std::string log;
    {
        std::lock_guard<std::mutex> lock(openmesh_mutex());
        register_readers();
        LogCapture capture;
        om::IO::Options options; // Default: positions and faces only
        if (format == MeshFormat::stl && g.binary) options += om::IO::Options::Binary;
        try
        {
            read_ok = om::IO::IOManager().read(filename, imp, options);
        }
        catch (const std::exception& e)
        {
            read_ok = false;
            log = std::string("exception: ") + e.what();
        }
        if (log.empty()) log = capture.first_line();
    }
    if (!read_ok)
        return failed("OpenMesh could not read it" + (log.empty() ? std::string() : " (" + log + ")"));

    std::string halfedge_error = imp.resolve_halfedge_faces();
    if (!halfedge_error.empty()) return failed(halfedge_error);
    std::string problem = check_result(g, imp);
    if (!problem.empty()) return failed(problem);

    out.ok = true;
    out.mesh.positions = std::move(imp.positions);
    out.mesh.face_sizes = std::move(imp.face_sizes);
    out.mesh.indices = std::move(imp.indices);
    return out;
}

} // namespace

ReadResult read_mesh(const std::string& filename)
{
    try
    {
        return read_mesh_impl(filename);
    }
    catch (const std::bad_alloc&)
    {
        ReadResult r;
        r.message = filename + ": out of memory";
        return r;
    }
    catch (const std::exception& e)
    {
        ReadResult r;
        r.message = filename + ": " + e.what();
        return r;
    }
}

const std::vector<std::string>& readable_extensions()
{
    static const std::vector<std::string> ext = {"obj", "off", "ply", "stl", "om"};
    return ext;
}

} // namespace hamstrip::io
