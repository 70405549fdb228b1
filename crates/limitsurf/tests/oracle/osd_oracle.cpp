// OpenSubdiv reference oracle for the limitsurf test-suite.
//
//   osd_oracle refine MESH.obj --levels N [SCHEME]
//   osd_oracle bench  MESH.obj --levels N --reps R [SCHEME]
//   osd_oracle eval   MESH.obj --points FILE [SCHEME] [--method bfr|patch]
//                     [--level N] [--reps R]
//   osd_oracle memory MESH.obj [SCHEME] [--level N] [--reps R]
//   osd_oracle param  N
//   osd_oracle fvar   MESH.obj --levels N [SCHEME] [--points FILE]
//
//   SCHEME: [--boundary none|edge-only|edge-and-corner]
//           [--crease-method uniform|chaikin] [--triangles catmark|smooth]
//           [--fvar none|corners-only|corners-plus1|corners-plus2|boundaries|all]
//
// MESH.obj holds "v x y z" and "f i j k ..." lines (1-based, "i/t/n" and
// negative indices allowed) and optionally OpenSubdiv's regression-shape
// tag lines "t crease|corner|hole|interpolateboundary|creasemethod|
// smoothtriangles ..." (0-based indices; syntax at readObj).  Other lines
// are ignored, except that an unknown tag is an error.  The SCHEME flags
// override the file's tags; with neither, the boundary rule is edge-only,
// creases uniform ("normal") and triangles Catmark, as in OpenSubdiv's
// regression harness.  The cage goes to OpenSubdiv unchanged: non-manifold
// edges, bowtie vertices, degenerate faces and back-to-back faces are
// OpenSubdiv's to accept or refuse (refusal is exit 2 with its messages).
//
// "refine" prints, for every level 1..N, the refined positions, faces (hole
// faces included, listed on a "holes" line) and the limit position/tangents
// of that level's vertices (see printLevel).  "bench" prints one JSON line
// of median timings.  "eval" evaluates the limit surface (position and first
// derivatives) at "face u v" points, through Bfr or through a Far patch
// table (see runEval); a point on a face without a limit surface (a hole, or
// a boundary face excluded by boundary "none") prints "none".  "memory"
// prints one JSON line: the peak-RSS growth and time of building the
// adaptive patch table "eval --method patch" uses (see runMemory).  "param"
// prints Bfr's parameterization of an N-gon (see runParam).  Any usage,
// input or OpenSubdiv error is reported on stderr with exit status 2, so the
// Rust harness can tell "oracle rejected the input" apart from a crash.
//
// Exactness.  The refined positions (PrimvarRefiner::Interpolate) apply the
// rules exactly.  The "l" lines come from PrimvarRefiner::Limit, which is
// NOT the true limit at (1) vertices that still have semi-sharp sharpness
// left at that level (it applies the crease or corner mask although the
// sharpness decays later), (2) darts (smooth mask; OpenSubdiv has no exact
// dart limit at any level: Limit converges only by a factor ~0.3-0.6 per
// level there), and (3) interior valence-2 vertices (corner mask).  Compare
// such vertices with "eval --method patch" at the vertex instead.  The patch
// table is built with useInfSharpPatch, which makes it exact on infinitely
// sharp features; Bfr is the weaker reference with Chaikin creases (about
// 1e-3 off even at level 10) and next to darts.
//
// "fvar" refines the file's texture coordinates ("vt" lines, "f v/t"
// corners) as OpenSubdiv's face-varying channel 0 under --fvar (default
// OpenSubdiv's, boundaries), and prints per level the values of every face
// corner and their PrimvarRefiner::LimitFaceVarying (see runFvar); with
// --points, the channel's limit at "face u v" points from a Far patch table
// with face-varying patches (see evalFvarPatch).
//
// Build: g++ -O2 -std=c++14 osd_oracle.cpp -o osd_oracle -losdCPU

#include <opensubdiv/bfr/limits.h>
#include <opensubdiv/bfr/parameterization.h>
#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/bfr/surface.h>
#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTable.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/ptexIndices.h>
#include <opensubdiv/far/stencilTable.h>
#include <opensubdiv/far/stencilTableFactory.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>
#include <opensubdiv/sdc/options.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace OpenSubdiv;

namespace {

// Thrown for anything the caller did wrong (or OpenSubdiv refused); main()
// turns it into "message on stderr, exit 2".
struct OracleError : std::runtime_error {
    explicit OracleError(const std::string &m) : std::runtime_error(m) {}
};

// Primvar type for PrimvarRefiner / StencilTable: the templates only need
// Clear() and AddWithWeight().  Weights arrive as double because every
// refiner and table here is instantiated with REAL = double.
struct Point3 {
    double p[3];
    void Clear() { p[0] = p[1] = p[2] = 0.0; }
    void AddWithWeight(const Point3 &s, double w) {
        p[0] += w * s.p[0];
        p[1] += w * s.p[1];
        p[2] += w * s.p[2];
    }
};

// Scheme options that a "t" tag line or a command-line flag may set; each
// "has" flag says whether it was given.  Resolution order: command line,
// then the file's tags, then the defaults of OpenSubdiv's regression harness
// (edge-only boundaries, uniform creases, Catmark triangles).
struct SchemeChoice {
    bool hasBoundary = false, hasCreaseMethod = false, hasTriangles = false;
    Sdc::Options::VtxBoundaryInterpolation boundary = Sdc::Options::VTX_BOUNDARY_EDGE_ONLY;
    Sdc::Options::CreasingMethod creaseMethod = Sdc::Options::CREASE_UNIFORM;
    Sdc::Options::TriangleSubdivision triangles = Sdc::Options::TRI_SUB_CATMARK;
    bool hasFvar = false;
    Sdc::Options::FVarLinearInterpolation fvar = Sdc::Options::FVAR_LINEAR_BOUNDARIES;
};

// Sharpness tags, in the form Far::TopologyDescriptor takes them.
struct MeshTags {
    std::vector<Far::Index> creasePairs;  // two vertices per crease edge
    std::vector<float> creaseWeights;     // one per crease edge
    std::vector<Far::Index> cornerVerts;
    std::vector<float> cornerWeights;
    std::vector<Far::Index> holes;
    // Source line of each crease edge / corner / hole, for error messages.
    std::vector<int> creaseLines, cornerLines, holeLines;
    SchemeChoice scheme;
};

struct ObjMesh {
    std::vector<Point3> positions;
    std::vector<int> vertsPerFace;
    std::vector<Far::Index> faceVerts;
    std::vector<Point3> uvs;           // "vt u v" (z = 0), channel 0's values
    std::vector<Far::Index> faceUvs;   // one per corner, or empty
    MeshTags tags;
};

struct Args {
    std::string mode;
    std::string path;
    int levels = -1;
    int reps = -1;
    SchemeChoice scheme;  // --boundary, --crease-method, --triangles
    // eval only:
    std::string pointsPath;
    std::string method = "bfr";
    int level = -1;  // -1: OpenSubdiv's Bfr defaults, or isolation 10 for patch
    // param only:
    int faceSize = 0;
};

typedef std::unique_ptr<Far::TopologyRefiner> RefinerPtr;

// OpenSubdiv reports problems through a global callback and carries on; we
// want a hard failure instead of silently comparing against garbage.
void onOsdError(Far::ErrorType, const char *message) {
    throw OracleError(std::string("OpenSubdiv error: ") + message);
}

// Warnings since createRefiner last cleared them, so that a refusal to build
// a refiner can report what OpenSubdiv complained about.
std::vector<std::string> g_warnings;

void onOsdWarning(const char *message) {
    std::fprintf(stderr, "OpenSubdiv warning: %s\n", message);
    g_warnings.push_back(message);
}

// ---------------------------------------------------------------- input ---

// Face tokens may be "i", "i/t" or "i/t/n"; only the vertex index matters.
// Negative indices are OBJ's "relative to the end" form.
std::string lineRef(int lineNo);

Far::Index parseFaceIndex(const std::string &tok, size_t numVerts, int lineNo) {
    char *end = nullptr;
    long idx = std::strtol(tok.c_str(), &end, 10);
    if (end == tok.c_str() || (*end != '\0' && *end != '/'))
        throw OracleError("line " + std::to_string(lineNo) + ": bad face index '" + tok + "'");
    if (idx < 0) idx += static_cast<long>(numVerts) + 1;
    if (idx < 1 || idx > static_cast<long>(numVerts))
        throw OracleError("line " + std::to_string(lineNo) + ": face index " + tok +
                          " out of range (" + std::to_string(numVerts) + " vertices so far)");
    return static_cast<Far::Index>(idx - 1);
}

void parseVertexLine(std::istringstream &ls, ObjMesh &mesh, int lineNo) {
    Point3 v;
    if (!(ls >> v.p[0] >> v.p[1] >> v.p[2]))
        throw OracleError("line " + std::to_string(lineNo) + ": expected 'v x y z'");
    mesh.positions.push_back(v);
}

void parseTextureLine(std::istringstream &ls, ObjMesh &mesh, int lineNo) {
    Point3 t;
    t.p[1] = t.p[2] = 0.0;
    if (!(ls >> t.p[0])) throw OracleError(lineRef(lineNo) + "expected 'vt u [v]'");
    if (!(ls >> t.p[1])) t.p[1] = 0.0;
    mesh.uvs.push_back(t);
}

void parseFaceLine(std::istringstream &ls, ObjMesh &mesh, int lineNo) {
    std::string tok;
    int n = 0, withUv = 0;
    while (ls >> tok) {
        mesh.faceVerts.push_back(parseFaceIndex(tok, mesh.positions.size(), lineNo));
        const size_t slash = tok.find('/');
        if (slash != std::string::npos && slash + 1 < tok.size() && tok[slash + 1] != '/') {
            mesh.faceUvs.push_back(parseFaceIndex(tok.substr(slash + 1), mesh.uvs.size(), lineNo));
            ++withUv;
        }
        ++n;
    }
    if (withUv != 0 && withUv != n)
        throw OracleError(lineRef(lineNo) + "some corners name a texture coordinate, some not");
    if (n < 3)
        throw OracleError("line " + std::to_string(lineNo) + ": face with fewer than 3 vertices");
    mesh.vertsPerFace.push_back(n);
}

// ---- tags
//
// OpenSubdiv's regression shapes (regression/common/shape_utils.cpp and
// far_utils.h) carry sharpness and scheme options in OBJ lines
//   t NAME nints/nfloats/nstrings  ints...  floats...  strings...
// with 0-based vertex and face indices.  Accepted here, with the counts
// required to match the arguments exactly:
//   t crease 2k/1/0 or 2k/k/0  i0 i1 i2 i3 ...  s | s0 s1 ...
//       edges (i0,i1), (i2,i3), ... (pairs, not a chain), each an edge of
//       some face, with one sharpness each or one shared by all;
//   t corner k/1/0 or k/k/0  v0 v1 ...  s | s0 s1 ...
//   t hole k/0/0  f0 f1 ...
//   t interpolateboundary 1/0/0 0|1|2     none | edge-and-corner | edge-only
//   t creasemethod 0/0/1 normal|chaikin   (normal is the uniform rule)
//   t smoothtriangles 0/0/1 catmark|smooth
// Sharpness is read as a float, as OpenSubdiv stores it; negative values are
// raised to 0 (smooth), as the regression harness does.  Later tags for the
// same edge or vertex override earlier ones.  Any other tag is an error.

struct TagLine {
    std::string name;
    std::vector<int> ints;
    std::vector<float> floats;
    std::vector<std::string> strings;
};

std::string lineRef(int lineNo) { return "line " + std::to_string(lineNo) + ": "; }

TagLine parseTagLine(std::istringstream &ls, int lineNo) {
    const std::string where = lineRef(lineNo);
    TagLine t;
    std::string counts;
    if (!(ls >> t.name >> counts))
        throw OracleError(where + "expected 't NAME nints/nfloats/nstrings ...'");
    int n[3];
    char slash1 = 0, slash2 = 0, extra = 0;
    if (std::sscanf(counts.c_str(), "%d%c%d%c%d%c", &n[0], &slash1, &n[1], &slash2, &n[2],
                    &extra) != 5 ||
        slash1 != '/' || slash2 != '/' || n[0] < 0 || n[1] < 0 || n[2] < 0)
        throw OracleError(where + "tag '" + t.name + "': expected counts 'nints/nfloats/nstrings', got '" +
                          counts + "'");
    std::string tok;
    for (int i = 0; i < n[0]; ++i) {
        char *end = nullptr;
        long v = 0;
        if (ls >> tok) v = std::strtol(tok.c_str(), &end, 10);
        if (!end || end == tok.c_str() || *end != '\0' || v < -0x7fffffffL || v > 0x7fffffffL)
            throw OracleError(where + "tag '" + t.name + "': integer " + std::to_string(i + 1) +
                              " of " + std::to_string(n[0]) + " missing or malformed");
        t.ints.push_back(static_cast<int>(v));
    }
    for (int i = 0; i < n[1]; ++i) {
        char *end = nullptr;
        float v = 0.0f;
        // strtof, not strtod: OpenSubdiv keeps sharpness as float, and the
        // direct conversion avoids double rounding.
        if (ls >> tok) v = std::strtof(tok.c_str(), &end);
        if (!end || end == tok.c_str() || *end != '\0' || !std::isfinite(v))
            throw OracleError(where + "tag '" + t.name + "': float " + std::to_string(i + 1) +
                              " of " + std::to_string(n[1]) + " missing or malformed");
        t.floats.push_back(v);
    }
    for (int i = 0; i < n[2]; ++i) {
        if (!(ls >> tok))
            throw OracleError(where + "tag '" + t.name + "': string " + std::to_string(i + 1) +
                              " of " + std::to_string(n[2]) + " missing");
        t.strings.push_back(tok);
    }
    if (ls >> tok)
        throw OracleError(where + "tag '" + t.name + "': unexpected extra argument '" + tok +
                          "' after " + counts + " arguments");
    return t;
}

void requireCounts(const TagLine &t, int lineNo, bool ok, const char *expected) {
    if (!ok)
        throw OracleError(lineRef(lineNo) + "tag '" + t.name + "' expects " + expected + ", got " +
                          std::to_string(t.ints.size()) + "/" + std::to_string(t.floats.size()) +
                          "/" + std::to_string(t.strings.size()));
}

// Index k's sharpness: one per item, or one shared by all.
float tagSharpness(const TagLine &t, size_t k) {
    return std::max(0.0f, t.floats.size() == 1 ? t.floats[0] : t.floats[k]);
}

void applyTag(const TagLine &t, MeshTags &tags, int lineNo) {
    const std::string where = lineRef(lineNo);
    const size_t ni = t.ints.size(), nf = t.floats.size();
    const bool noStrings = t.strings.empty();
    if (t.name == "crease") {
        requireCounts(t, lineNo, ni >= 2 && ni % 2 == 0 && (nf == 1 || nf == ni / 2) && noStrings,
                      "2k/1/0 or 2k/k/0 (vertex pairs, one shared or one sharpness per pair)");
        for (size_t k = 0; k < ni / 2; ++k) {
            tags.creasePairs.push_back(t.ints[2 * k]);
            tags.creasePairs.push_back(t.ints[2 * k + 1]);
            tags.creaseWeights.push_back(tagSharpness(t, k));
            tags.creaseLines.push_back(lineNo);
        }
    } else if (t.name == "corner") {
        requireCounts(t, lineNo, ni >= 1 && (nf == 1 || nf == ni) && noStrings,
                      "k/1/0 or k/k/0 (vertices, one shared or one sharpness each)");
        for (size_t k = 0; k < ni; ++k) {
            tags.cornerVerts.push_back(t.ints[k]);
            tags.cornerWeights.push_back(tagSharpness(t, k));
            tags.cornerLines.push_back(lineNo);
        }
    } else if (t.name == "hole") {
        requireCounts(t, lineNo, ni >= 1 && nf == 0 && noStrings, "k/0/0 (face indices)");
        for (size_t k = 0; k < ni; ++k) {
            tags.holes.push_back(t.ints[k]);
            tags.holeLines.push_back(lineNo);
        }
    } else if (t.name == "interpolateboundary") {
        requireCounts(t, lineNo, ni == 1 && nf == 0 && noStrings, "1/0/0");
        static const Sdc::Options::VtxBoundaryInterpolation rule[3] = {
            Sdc::Options::VTX_BOUNDARY_NONE, Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER,
            Sdc::Options::VTX_BOUNDARY_EDGE_ONLY};
        if (t.ints[0] < 0 || t.ints[0] > 2)
            throw OracleError(where + "interpolateboundary expects 0 (none), 1 (edge-and-corner) "
                                      "or 2 (edge-only), got " + std::to_string(t.ints[0]));
        tags.scheme.boundary = rule[t.ints[0]];
        tags.scheme.hasBoundary = true;
    } else if (t.name == "creasemethod") {
        requireCounts(t, lineNo, ni == 0 && nf == 0 && t.strings.size() == 1, "0/0/1");
        if (t.strings[0] == "normal") tags.scheme.creaseMethod = Sdc::Options::CREASE_UNIFORM;
        else if (t.strings[0] == "chaikin") tags.scheme.creaseMethod = Sdc::Options::CREASE_CHAIKIN;
        else
            throw OracleError(where + "creasemethod expects normal or chaikin, got '" +
                              t.strings[0] + "'");
        tags.scheme.hasCreaseMethod = true;
    } else if (t.name == "smoothtriangles") {
        requireCounts(t, lineNo, ni == 0 && nf == 0 && t.strings.size() == 1, "0/0/1");
        if (t.strings[0] == "catmark") tags.scheme.triangles = Sdc::Options::TRI_SUB_CATMARK;
        else if (t.strings[0] == "smooth") tags.scheme.triangles = Sdc::Options::TRI_SUB_SMOOTH;
        else
            throw OracleError(where + "smoothtriangles expects catmark or smooth, got '" +
                              t.strings[0] + "'");
        tags.scheme.hasTriangles = true;
    } else {
        throw OracleError(where + "unsupported tag '" + t.name +
                          "' (supported: crease, corner, hole, interpolateboundary, "
                          "creasemethod, smoothtriangles)");
    }
}

// Index checks OpenSubdiv does not make (or only warns about), done once the
// whole file is read since tags may precede the elements they name.  Edges
// are looked up among the faces' consecutive vertex pairs, so creases on
// non-manifold or degenerate edges are found as OpenSubdiv would find them.
void validateTags(const ObjMesh &mesh) {
    const MeshTags &t = mesh.tags;
    const long nv = static_cast<long>(mesh.positions.size());
    const long nf = static_cast<long>(mesh.vertsPerFace.size());
    std::vector<std::pair<Far::Index, Far::Index> > edges;
    for (size_t f = 0, base = 0; f < mesh.vertsPerFace.size(); base += mesh.vertsPerFace[f++]) {
        const int n = mesh.vertsPerFace[f];
        for (int k = 0; k < n; ++k) {
            Far::Index a = mesh.faceVerts[base + k], b = mesh.faceVerts[base + (k + 1) % n];
            edges.push_back(std::make_pair(std::min(a, b), std::max(a, b)));
        }
    }
    std::sort(edges.begin(), edges.end());
    for (size_t k = 0; k < t.creaseWeights.size(); ++k) {
        const Far::Index a = t.creasePairs[2 * k], b = t.creasePairs[2 * k + 1];
        const std::string pair = "(" + std::to_string(a) + ", " + std::to_string(b) + ")";
        if (a < 0 || a >= nv || b < 0 || b >= nv)
            throw OracleError(lineRef(t.creaseLines[k]) + "crease " + pair +
                              ": vertex out of range (" + std::to_string(nv) + " vertices)");
        if (!std::binary_search(edges.begin(), edges.end(),
                                std::make_pair(std::min(a, b), std::max(a, b))))
            throw OracleError(lineRef(t.creaseLines[k]) + "crease " + pair +
                              " is not an edge of any face");
    }
    for (size_t k = 0; k < t.cornerVerts.size(); ++k)
        if (t.cornerVerts[k] < 0 || t.cornerVerts[k] >= nv)
            throw OracleError(lineRef(t.cornerLines[k]) + "corner vertex " +
                              std::to_string(t.cornerVerts[k]) + " out of range (" +
                              std::to_string(nv) + " vertices)");
    for (size_t k = 0; k < t.holes.size(); ++k)
        if (t.holes[k] < 0 || t.holes[k] >= nf)
            throw OracleError(lineRef(t.holeLines[k]) + "hole face " + std::to_string(t.holes[k]) +
                              " out of range (" + std::to_string(nf) + " faces)");
}

ObjMesh readObj(const std::string &path) {
    std::ifstream in(path.c_str());
    if (!in) throw OracleError("cannot open '" + path + "'");
    ObjMesh mesh;
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        std::istringstream ls(line);
        std::string kind;
        if (!(ls >> kind)) continue;
        if (kind == "v") parseVertexLine(ls, mesh, lineNo);
        else if (kind == "f") parseFaceLine(ls, mesh, lineNo);
        else if (kind == "vt") parseTextureLine(ls, mesh, lineNo);
        else if (kind == "t") applyTag(parseTagLine(ls, lineNo), mesh.tags, lineNo);
    }
    if (mesh.vertsPerFace.empty()) throw OracleError("'" + path + "' has no faces");
    if (!mesh.faceUvs.empty() && mesh.faceUvs.size() != mesh.faceVerts.size())
        throw OracleError("'" + path + "': some faces name texture coordinates, some not");
    validateTags(mesh);
    return mesh;
}

int parseIntInRange(const char *flag, const char *value, int minValue, int maxValue) {
    char *end = nullptr;
    long v = std::strtol(value, &end, 10);
    if (*value == '\0' || *end != '\0' || v < minValue || v > maxValue)
        throw OracleError(std::string(flag) + " expects an integer in " +
                          std::to_string(minValue) + ".." + std::to_string(maxValue) +
                          ", got '" + value + "'");
    return static_cast<int>(v);
}

int parsePositiveInt(const char *flag, const char *value, int maxValue) {
    return parseIntInRange(flag, value, 1, maxValue);
}

std::string parseMethod(const std::string &s) {
    if (s == "bfr" || s == "patch") return s;
    throw OracleError("--method expects bfr or patch, got '" + s + "'");
}

void parseBoundary(const std::string &s, SchemeChoice &c) {
    if (s == "edge-only") c.boundary = Sdc::Options::VTX_BOUNDARY_EDGE_ONLY;
    else if (s == "edge-and-corner") c.boundary = Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER;
    else if (s == "none") c.boundary = Sdc::Options::VTX_BOUNDARY_NONE;
    else throw OracleError("--boundary expects none, edge-only or edge-and-corner, got '" + s + "'");
    c.hasBoundary = true;
}

void parseCreaseMethod(const std::string &s, SchemeChoice &c) {
    if (s == "uniform") c.creaseMethod = Sdc::Options::CREASE_UNIFORM;
    else if (s == "chaikin") c.creaseMethod = Sdc::Options::CREASE_CHAIKIN;
    else throw OracleError("--crease-method expects uniform or chaikin, got '" + s + "'");
    c.hasCreaseMethod = true;
}

void parseTriangles(const std::string &s, SchemeChoice &c) {
    if (s == "catmark") c.triangles = Sdc::Options::TRI_SUB_CATMARK;
    else if (s == "smooth") c.triangles = Sdc::Options::TRI_SUB_SMOOTH;
    else throw OracleError("--triangles expects catmark or smooth, got '" + s + "'");
    c.hasTriangles = true;
}

void parseFvar(const std::string &s, SchemeChoice &c) {
    typedef Sdc::Options O;
    if (s == "none") c.fvar = O::FVAR_LINEAR_NONE;
    else if (s == "corners-only") c.fvar = O::FVAR_LINEAR_CORNERS_ONLY;
    else if (s == "corners-plus1") c.fvar = O::FVAR_LINEAR_CORNERS_PLUS1;
    else if (s == "corners-plus2") c.fvar = O::FVAR_LINEAR_CORNERS_PLUS2;
    else if (s == "boundaries") c.fvar = O::FVAR_LINEAR_BOUNDARIES;
    else if (s == "all") c.fvar = O::FVAR_LINEAR_ALL;
    else throw OracleError("--fvar expects none, corners-only, corners-plus1, corners-plus2, "
                           "boundaries or all, got '" + s + "'");
    c.hasFvar = true;
}

const char *USAGE =
    "usage: osd_oracle refine MESH.obj --levels N [SCHEME]\n"
    "       osd_oracle bench  MESH.obj --levels N --reps R [SCHEME]\n"
    "       osd_oracle eval   MESH.obj --points FILE [SCHEME] [--method bfr|patch]\n"
    "                         [--level N] [--reps R]\n"
    "       osd_oracle memory MESH.obj [SCHEME] [--level N] [--reps R]\n"
    "       osd_oracle param  N\n"
    "       osd_oracle fvar   MESH.obj --levels N [SCHEME] [--fvar RULE] [--points FILE]\n"
    "SCHEME: [--boundary none|edge-only|edge-and-corner] [--crease-method uniform|chaikin]\n"
    "        [--triangles catmark|smooth]  (override the file's t tags)";

// Flags each mode accepts; anything else is a usage error, so a typo or a
// flag meant for another mode can never be silently ignored.
bool flagAllowed(const std::string &mode, const std::string &flag) {
    if (flag == "--boundary" || flag == "--crease-method" || flag == "--triangles") return true;
    if (mode == "refine") return flag == "--levels";
    if (mode == "bench") return flag == "--levels" || flag == "--reps";
    if (mode == "memory") return flag == "--level" || flag == "--reps";
    if (mode == "fvar") return flag == "--levels" || flag == "--fvar" || flag == "--points";
    return flag == "--points" || flag == "--method" || flag == "--level" || flag == "--reps";
}

Args parseArgs(int argc, char **argv) {
    if (argc < 3) throw OracleError(USAGE);
    Args a;
    a.mode = argv[1];
    if (a.mode == "param") {
        if (argc != 3) throw OracleError(USAGE);
        a.faceSize = parseIntInRange("param N", argv[2], 3, Bfr::Limits::MaxFaceSize());
        return a;
    }
    a.path = argv[2];
    if (a.mode != "refine" && a.mode != "bench" && a.mode != "eval" && a.mode != "memory" &&
        a.mode != "fvar")
        throw OracleError(USAGE);
    for (int i = 3; i < argc; i += 2) {
        std::string flag = argv[i];
        if (!flagAllowed(a.mode, flag))
            throw OracleError("unknown option '" + flag + "' for " + a.mode + "\n" + USAGE);
        if (i + 1 >= argc) throw OracleError(flag + " needs a value\n" + USAGE);
        // UniformOptions and the stencil factory store the level in 4 bits.
        if (flag == "--levels") a.levels = parsePositiveInt("--levels", argv[i + 1], 15);
        else if (flag == "--reps")
            a.reps = parseIntInRange("--reps", argv[i + 1], a.mode == "eval" ? 0 : 1, 1000000);
        else if (flag == "--boundary") parseBoundary(argv[i + 1], a.scheme);
        else if (flag == "--crease-method") parseCreaseMethod(argv[i + 1], a.scheme);
        else if (flag == "--triangles") parseTriangles(argv[i + 1], a.scheme);
        else if (flag == "--fvar") parseFvar(argv[i + 1], a.scheme);
        else if (flag == "--points") a.pointsPath = argv[i + 1];
        else if (flag == "--method") a.method = parseMethod(argv[i + 1]);
        // PatchParam packs a patch's depth in 4 bits and its (u,v) index in
        // 10 bits each, so neither adaptive isolation nor Bfr's internal
        // patches can go deeper than 10.
        else if (flag == "--level") a.level = parsePositiveInt("--level", argv[i + 1], 10);
    }
    if (a.mode == "eval") {
        if (a.pointsPath.empty()) throw OracleError(std::string("--points is required\n") + USAGE);
        if (a.reps < 0) a.reps = 0;
        return a;
    }
    if (a.mode == "memory") {
        if (a.reps < 0) a.reps = 1;
        return a;
    }
    if (a.levels < 0) throw OracleError(std::string("--levels is required\n") + USAGE);
    if (a.mode == "bench" && a.reps < 0) throw OracleError(std::string("--reps is required\n") + USAGE);
    return a;
}

// ------------------------------------------------------------ refinement ---

// Command line over file tags over the regression harness' defaults.
Sdc::Options schemeOptions(const ObjMesh &mesh, const Args &args) {
    const SchemeChoice &cli = args.scheme, &file = mesh.tags.scheme;
    Sdc::Options sdc;
    sdc.SetVtxBoundaryInterpolation(cli.hasBoundary ? cli.boundary : file.boundary);
    sdc.SetCreasingMethod(cli.hasCreaseMethod ? cli.creaseMethod : file.creaseMethod);
    sdc.SetTriangleSubdivision(cli.hasTriangles ? cli.triangles : file.triangles);
    sdc.SetFVarLinearInterpolation(cli.hasFvar ? cli.fvar : file.fvar);
    return sdc;
}

// The unrefined base mesh; every mode derives its refiner from this.  The
// topology goes to OpenSubdiv as it is (non-manifold edges, bowties,
// degenerate faces included); if OpenSubdiv refuses it, the error carries
// the warnings it printed on the way.
RefinerPtr createRefiner(const ObjMesh &mesh, const Args &args) {
    const MeshTags &tags = mesh.tags;
    Far::TopologyDescriptor desc;
    desc.numVertices = static_cast<int>(mesh.positions.size());
    desc.numFaces = static_cast<int>(mesh.vertsPerFace.size());
    desc.numVertsPerFace = mesh.vertsPerFace.data();
    desc.vertIndicesPerFace = mesh.faceVerts.data();
    desc.numCreases = static_cast<int>(tags.creaseWeights.size());
    desc.creaseVertexIndexPairs = tags.creasePairs.data();
    desc.creaseWeights = tags.creaseWeights.data();
    desc.numCorners = static_cast<int>(tags.cornerWeights.size());
    desc.cornerVertexIndices = tags.cornerVerts.data();
    desc.cornerWeights = tags.cornerWeights.data();
    desc.numHoles = static_cast<int>(tags.holes.size());
    desc.holeIndices = tags.holes.data();
    Far::TopologyDescriptor::FVarChannel channel;
    if (!mesh.faceUvs.empty()) {
        channel.numValues = static_cast<int>(mesh.uvs.size());
        channel.valueIndices = mesh.faceUvs.data();
        desc.numFVarChannels = 1;
        desc.fvarChannels = &channel;
    }

    typedef Far::TopologyRefinerFactory<Far::TopologyDescriptor> Factory;
    g_warnings.clear();
    RefinerPtr refiner(
        Factory::Create(desc, Factory::Options(Sdc::SCHEME_CATMARK, schemeOptions(mesh, args))));
    // TopologyDescriptor only warns about (and drops) a crease or corner it
    // cannot find; validateTags should have caught those, but never go on
    // with a tag silently lost.
    bool lostTag = false;
    for (const std::string &w : g_warnings)
        lostTag = lostTag || w.find("specified to be sharp does not exist") != std::string::npos;
    if (!refiner || lostTag) {
        std::string msg = refiner ? "OpenSubdiv dropped a sharpness tag"
                                  : "OpenSubdiv rejected the mesh topology";
        for (const std::string &w : g_warnings) msg += "; " + w;
        throw OracleError(msg);
    }
    return refiner;
}

RefinerPtr buildRefiner(const ObjMesh &mesh, const Args &args, int levels) {
    RefinerPtr refiner = createRefiner(mesh, args);
    // Full topology in the last level is what PrimvarRefiner::Limit needs;
    // bench uses the same setting so both modes refine identically.
    Far::TopologyRefiner::UniformOptions uniform(levels);
    uniform.fullTopologyInLastLevel = true;
    refiner->RefineUniform(uniform);
    return refiner;
}

// levelPositions[L] holds the vertices of level L; [0] is the base mesh.
typedef std::vector<std::vector<Point3> > LevelPositions;

void interpolateAllLevels(const Far::TopologyRefiner &refiner, LevelPositions &lp) {
    Far::PrimvarRefinerReal<double> primvar(refiner);
    for (int level = 1; level <= refiner.GetMaxLevel(); ++level)
        primvar.Interpolate(level, lp[level - 1], lp[level]);
}

LevelPositions allocateLevels(const Far::TopologyRefiner &refiner, const ObjMesh &mesh) {
    LevelPositions lp(refiner.GetMaxLevel() + 1);
    lp[0] = mesh.positions;
    for (int level = 1; level <= refiner.GetMaxLevel(); ++level)
        lp[level].resize(refiner.GetLevel(level).GetNumVertices());
    return lp;
}

// ---------------------------------------------------------------- output ---

void printPoint(const char *tag, const Point3 &v) {
    std::printf("%s %.17g %.17g %.17g", tag, v.p[0], v.p[1], v.p[2]);
}

// One level:
//   level L NV NF
//   v x y z                     NV lines, the refined positions
//   f n i0 .. i(n-1)            NF lines, all refined faces, holes included
//   holes K f1 .. fK            the faces among them that are holes
//   l x y z t1x t1y t1z t2x t2y t2z   NV lines, PrimvarRefiner::Limit
// Hole faces are still refined (and numbered) by OpenSubdiv, so the child
// numbering is the same with and without holes; they just have no surface.
void printLevel(const Far::TopologyRefiner &refiner, const std::vector<Point3> &pos) {
    const int level = refiner.GetMaxLevel();
    const Far::TopologyLevel &tl = refiner.GetLevel(level);
    const int nv = tl.GetNumVertices(), nf = tl.GetNumFaces();
    std::printf("level %d %d %d\n", level, nv, nf);
    for (int i = 0; i < nv; ++i) {
        printPoint("v", pos[i]);
        std::printf("\n");
    }
    for (int f = 0; f < nf; ++f) {
        Far::ConstIndexArray fv = tl.GetFaceVertices(f);
        std::printf("f %d", fv.size());
        for (int k = 0; k < fv.size(); ++k) std::printf(" %d", fv[k]);
        std::printf("\n");
    }
    std::vector<int> holes;
    for (int f = 0; f < nf; ++f)
        if (tl.IsFaceHole(f)) holes.push_back(f);
    std::printf("holes %d", static_cast<int>(holes.size()));
    for (int f : holes) std::printf(" %d", f);
    std::printf("\n");
    std::vector<Point3> lim(nv), t1(nv), t2(nv);
    Far::PrimvarRefinerReal<double>(refiner).Limit(pos, lim, t1, t2);
    for (int i = 0; i < nv; ++i) {
        printPoint("l", lim[i]);
        std::printf(" %.17g %.17g %.17g %.17g %.17g %.17g\n", t1[i].p[0], t1[i].p[1], t1[i].p[2],
                    t2[i].p[0], t2[i].p[1], t2[i].p[2]);
    }
}

// Limit() only evaluates the refiner's last level, so each level L gets its
// own refiner refined to exactly L levels.
int runRefine(const ObjMesh &mesh, const Args &args) {
    for (int level = 1; level <= args.levels; ++level) {
        RefinerPtr refiner = buildRefiner(mesh, args, level);
        LevelPositions lp = allocateLevels(*refiner, mesh);
        interpolateAllLevels(*refiner, lp);
        printLevel(*refiner, lp[level]);
    }
    return std::fflush(stdout) == 0 ? 0 : 2;
}

// ----------------------------------------------------------------- bench ---

typedef std::chrono::steady_clock Clock;

double secondsSince(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Results are folded into this so the optimiser cannot drop the timed work.
volatile double g_sink = 0.0;

void sinkPoints(const std::vector<Point3> &pts) {
    if (!pts.empty()) g_sink = g_sink + pts.front().p[0] + pts.back().p[2];
}

typedef Far::StencilTableReal<double> StencilTable;

std::unique_ptr<const StencilTable> buildStencils(const Far::TopologyRefiner &refiner) {
    Far::StencilTableFactoryReal<double>::Options o;
    o.interpolationMode = Far::StencilTableFactoryReal<double>::INTERPOLATE_VERTEX;
    o.generateIntermediateLevels = false;
    o.factorizeIntermediateLevels = true;
    o.generateControlVerts = false;
    o.maxLevel = refiner.GetMaxLevel();
    return std::unique_ptr<const StencilTable>(
        Far::StencilTableFactoryReal<double>::Create(refiner, o));
}

double maxAbsDiff(const std::vector<Point3> &a, const std::vector<Point3> &b) {
    double m = a.size() == b.size() ? 0.0 : INFINITY;
    for (size_t i = 0; i < a.size() && i < b.size(); ++i)
        for (int k = 0; k < 3; ++k) m = std::max(m, std::fabs(a[i].p[k] - b[i].p[k]));
    return m;
}

struct BenchSample {
    double topology, stencilTable, interpolate, stencilEval;
    int verticesOut, facesOut;
    double stencilVsInterpolate;
};

// Destination buffers are allocated outside the timed regions of t3 and t4
// so both measure pure arithmetic and are comparable with each other.
BenchSample benchOnce(const ObjMesh &mesh, const Args &args) {
    BenchSample s;
    Clock::time_point t0 = Clock::now();
    RefinerPtr refiner = buildRefiner(mesh, args, args.levels);
    s.topology = secondsSince(t0);

    t0 = Clock::now();
    std::unique_ptr<const StencilTable> stencils = buildStencils(*refiner);
    s.stencilTable = secondsSince(t0);
    if (!stencils) throw OracleError("StencilTableFactory::Create returned null");

    LevelPositions lp = allocateLevels(*refiner, mesh);
    t0 = Clock::now();
    interpolateAllLevels(*refiner, lp);
    s.interpolate = secondsSince(t0);
    sinkPoints(lp.back());

    std::vector<Point3> evaluated(stencils->GetNumStencils());
    t0 = Clock::now();
    stencils->UpdateValues(mesh.positions, evaluated);
    s.stencilEval = secondsSince(t0);
    sinkPoints(evaluated);

    const Far::TopologyLevel &last = refiner->GetLevel(args.levels);
    s.verticesOut = last.GetNumVertices();
    s.facesOut = last.GetNumFaces();
    // Both paths must produce the same points; a mismatch would mean the
    // stencil timing measured something other than the refinement.
    s.stencilVsInterpolate = maxAbsDiff(evaluated, lp.back());
    return s;
}

int runBench(const ObjMesh &mesh, const Args &args) {
    std::vector<double> t1, t2, t3, t4;
    BenchSample s = BenchSample();
    double worstDiff = 0.0;
    for (int r = 0; r < args.reps; ++r) {
        s = benchOnce(mesh, args);
        t1.push_back(s.topology);
        t2.push_back(s.stencilTable);
        t3.push_back(s.interpolate);
        t4.push_back(s.stencilEval);
        worstDiff = std::max(worstDiff, s.stencilVsInterpolate);
    }
    std::printf("{\"topology_seconds\": %.9g, \"stencil_table_seconds\": %.9g, "
                "\"interpolate_seconds\": %.9g, \"stencil_eval_seconds\": %.9g, "
                "\"vertices_out\": %d, \"faces_out\": %d, \"reps\": %d, "
                "\"levels\": %d, \"precision\": \"double\", "
                "\"stencil_vs_interpolate_max_abs_diff\": %.3g}\n",
                median(t1), median(t2), median(t3), median(t4), s.verticesOut, s.facesOut,
                args.reps, args.levels, worstDiff);
    return std::fflush(stdout) == 0 ? 0 : 2;
}

// ------------------------------------------------------------------ eval ---
//
// Points are (face, u, v) in Bfr's parameterization of the base face: the
// unit square for quads, and for other face sizes N Bfr's QUAD_SUBFACES
// layout, where sub-face i (the quad of the first refinement at corner i) is
// the half-unit square at (i % D, i / D), D = ceil(sqrt(N)), with corner i at
// its origin, the face centre at origin + (0.5, 0.5), u running towards
// corner i+1 and v towards corner i-1 (see runParam).  Both methods report P
// and the first derivatives with respect to exactly that (u, v).

struct EvalPoint {
    int face;
    double uv[2];
    int lineNo;  // in the points file, for error messages
};

bool parseDouble(const std::string &tok, double &out) {
    char *end = nullptr;
    out = std::strtod(tok.c_str(), &end);
    return end != tok.c_str() && *end == '\0' && std::isfinite(out);
}

bool parseFaceNumber(const std::string &tok, long &out) {
    char *end = nullptr;
    out = std::strtol(tok.c_str(), &end, 10);
    return end != tok.c_str() && *end == '\0';
}

std::vector<EvalPoint> readPoints(const std::string &path) {
    std::ifstream in(path.c_str());
    if (!in) throw OracleError("cannot open points file '" + path + "'");
    std::vector<EvalPoint> pts;
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        std::istringstream ls(line);
        std::vector<std::string> tok;
        std::string t;
        while (ls >> t) tok.push_back(t);
        if (tok.empty() || tok[0][0] == '#') continue;
        const std::string where = path + " line " + std::to_string(lineNo) + ": ";
        long face = 0;
        EvalPoint p;
        if (tok.size() != 3 || !parseFaceNumber(tok[0], face) || !parseDouble(tok[1], p.uv[0]) ||
            !parseDouble(tok[2], p.uv[1]))
            throw OracleError(where + "expected 'face u v' (integer, two finite numbers), got '" +
                              line + "'");
        if (face < 0 || face > 0x7fffffffL)
            throw OracleError(where + "face index " + tok[0] + " out of range");
        p.face = static_cast<int>(face);
        p.lineNo = lineNo;
        pts.push_back(p);
    }
    if (in.bad()) throw OracleError("cannot read points file '" + path + "'");
    return pts;
}

// Where a point lies for the patch table: Bfr's sub-face (always 0 for quads)
// and the normalized sub-face coordinates.  These are the Ptex coordinates of
// the sub-face's patches as they are, with no rotation: oracle_selftest checks
// both methods at sub-face corners against the limit points of the refined
// corners, and the patch table against Bfr inside n-gons.  duv[k][j] is d(st_k)/d(uv_j):
// Bfr's (u, v) are affine in (s, t) on each sub-face, so this converts patch
// derivatives into derivatives with respect to Bfr's (u, v).
struct SubFacePoint {
    int subFace;
    double st[2];
    double duv[2][2];
};

std::string describePoint(const EvalPoint &p) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(face %d, u %.17g, v %.17g)", p.face, p.uv[0], p.uv[1]);
    return buf;
}

// Rejects points outside the face's parameter domain.  For sub-faces the
// round trip through ConvertNormalizedSubFaceToCoord must reproduce (u, v),
// so coordinates in the gaps between tiles (or past the last tile) fail
// even where Bfr's own conversion would quietly clamp them to a tile.
SubFacePoint locatePoint(const Bfr::Parameterization &param, const EvalPoint &p,
                         const std::string &pointsPath) {
    const std::string where =
        pointsPath + " line " + std::to_string(p.lineNo) + ": point " + describePoint(p) + " ";
    SubFacePoint s;
    if (!param.HasSubFaces()) {
        if (!(p.uv[0] >= 0.0 && p.uv[0] <= 1.0 && p.uv[1] >= 0.0 && p.uv[1] <= 1.0))
            throw OracleError(where + "is outside the quad's domain [0,1]^2");
        s.subFace = 0;
        s.st[0] = p.uv[0];
        s.st[1] = p.uv[1];
        s.duv[0][0] = s.duv[1][1] = 1.0;
        s.duv[0][1] = s.duv[1][0] = 0.0;
        return s;
    }
    const int n = param.GetFaceSize();
    if (!(p.uv[0] >= 0.0 && p.uv[1] >= 0.0))
        throw OracleError(where + "has a negative coordinate");
    s.subFace = param.ConvertCoordToNormalizedSubFace(p.uv, s.st);
    double back[2];
    if (s.subFace >= 0 && s.subFace < n) param.ConvertNormalizedSubFaceToCoord(s.subFace, s.st, back);
    if (s.subFace < 0 || s.subFace >= n || !(s.st[0] >= 0.0 && s.st[0] <= 1.0) ||
        !(s.st[1] >= 0.0 && s.st[1] <= 1.0) || std::fabs(back[0] - p.uv[0]) > 1e-12 ||
        std::fabs(back[1] - p.uv[1]) > 1e-12)
        throw OracleError(where + "is outside the " + std::to_string(n) +
                          "-gon's sub-face domain (see 'osd_oracle param " + std::to_string(n) +
                          "')");
    // Columns of M = d(uv)/d(st), then invert.
    const double zero[2] = {0.0, 0.0}, eu[2] = {1.0, 0.0}, ev[2] = {0.0, 1.0};
    double o[2], a[2], b[2];
    param.ConvertNormalizedSubFaceToCoord(s.subFace, zero, o);
    param.ConvertNormalizedSubFaceToCoord(s.subFace, eu, a);
    param.ConvertNormalizedSubFaceToCoord(s.subFace, ev, b);
    const double m00 = a[0] - o[0], m10 = a[1] - o[1], m01 = b[0] - o[0], m11 = b[1] - o[1];
    const double det = m00 * m11 - m01 * m10;
    if (det == 0.0) throw OracleError(where + "maps to a degenerate sub-face");
    s.duv[0][0] = m11 / det;
    s.duv[0][1] = -m01 / det;
    s.duv[1][0] = -m10 / det;
    s.duv[1][1] = m00 / det;
    return s;
}

// Every point must name a face of the mesh and lie in its domain; checked
// up front so neither method starts work on bad input.
void checkPoints(const ObjMesh &mesh, const std::vector<EvalPoint> &pts,
                 const std::string &pointsPath) {
    const int nf = static_cast<int>(mesh.vertsPerFace.size());
    for (const EvalPoint &p : pts) {
        if (p.face >= nf)
            throw OracleError(pointsPath + " line " + std::to_string(p.lineNo) + ": face " +
                              std::to_string(p.face) + " out of range (mesh has " +
                              std::to_string(nf) + " faces)");
        Bfr::Parameterization param(Sdc::SCHEME_CATMARK, mesh.vertsPerFace[p.face]);
        if (!param.IsValid())
            throw OracleError("face " + std::to_string(p.face) + " of size " +
                              std::to_string(mesh.vertsPerFace[p.face]) +
                              " has no Bfr parameterization");
        locatePoint(param, p, pointsPath);
    }
}

// One result row: P, dP/du, dP/dv; or, for a point on a face that has no
// limit surface (a hole, including the boundary faces that boundary "none"
// turns into holes), none.
struct EvalResult {
    double v[9];
    bool none;
};

// Base faces without a limit surface, as OpenSubdiv tagged them.
std::vector<bool> baseHoles(const Far::TopologyRefiner &refiner) {
    const Far::TopologyLevel &base = refiner.GetLevel(0);
    std::vector<bool> holes(base.GetNumFaces());
    for (int f = 0; f < base.GetNumFaces(); ++f) holes[f] = base.IsFaceHole(f);
    return holes;
}

void setNone(EvalResult &r) {
    std::fill(r.v, r.v + 9, 0.0);
    r.none = true;
}

// ---- Bfr

typedef Bfr::RefinerSurfaceFactory<> BfrFactory;

BfrFactory::Options bfrOptions(const Args &args) {
    BfrFactory::Options o;
    if (args.level > 0) {
        o.SetApproxLevelSmooth(args.level);
        o.SetApproxLevelSharp(args.level);
    }
    return o;
}

struct BfrFace {
    Bfr::Surface<double> surface;
    std::vector<double> patchPoints;
};

typedef std::vector<std::unique_ptr<BfrFace> > BfrCache;

const BfrFace &bfrFace(const BfrFactory &factory, const std::vector<double> &meshPoints,
                       BfrCache &cache, int face) {
    std::unique_ptr<BfrFace> &slot = cache[face];
    if (slot) return *slot;
    std::unique_ptr<BfrFace> f(new BfrFace);
    if (!factory.InitVertexSurface<double>(face, &f->surface))
        throw OracleError("Bfr could not create a limit surface for face " + std::to_string(face));
    const Bfr::Surface<double>::PointDescriptor desc(3);
    f->patchPoints.resize(3 * static_cast<size_t>(f->surface.GetNumPatchPoints()));
    f->surface.PreparePatchPoints(meshPoints.data(), desc, f->patchPoints.data(), desc);
    slot = std::move(f);
    return *slot;
}

void evalBfr(const BfrFace &f, const double uv[2], EvalResult &r) {
    const Bfr::Surface<double>::PointDescriptor desc(3);
    f.surface.Evaluate(uv, f.patchPoints.data(), desc, r.v, r.v + 3, r.v + 6);
    r.none = false;
}

std::vector<double> flatPositions(const ObjMesh &mesh) {
    std::vector<double> flat;
    flat.reserve(3 * mesh.positions.size());
    for (const Point3 &p : mesh.positions) flat.insert(flat.end(), p.p, p.p + 3);
    return flat;
}

void evalAllBfr(const BfrFactory &factory, const std::vector<double> &meshPoints,
                const std::vector<bool> &holes, BfrCache &cache, const std::vector<EvalPoint> &pts,
                std::vector<EvalResult> &out) {
    for (size_t i = 0; i < pts.size(); ++i) {
        if (holes[pts[i].face]) setNone(out[i]);
        else evalBfr(bfrFace(factory, meshPoints, cache, pts[i].face), pts[i].uv, out[i]);
    }
}

// ---- Far patch table

struct PatchEvaluator {
    RefinerPtr refiner;
    std::unique_ptr<Far::PatchTable> table;
    std::unique_ptr<Far::PatchMap> patchMap;
    std::unique_ptr<Far::PtexIndices> ptex;
    std::vector<bool> holes;     // base faces without patches
    std::vector<Point3> points;  // all refined levels, then the end-cap local points
};

int patchIsolationLevel(const Args &args) { return args.level > 0 ? args.level : 10; }

Far::PatchTableFactory::Options patchOptions(const Args &args);
std::vector<Point3> refinedAndLocalPoints(const ObjMesh &mesh, const Far::TopologyRefiner &r,
                                          const Far::PatchTable &table);

std::unique_ptr<PatchEvaluator> buildPatchEvaluator(const ObjMesh &mesh, const Args &args) {
    std::unique_ptr<PatchEvaluator> pe(new PatchEvaluator);
    pe->refiner = createRefiner(mesh, args);
    const Far::PatchTableFactory::Options po = patchOptions(args);
    pe->refiner->RefineAdaptive(po.GetRefineAdaptiveOptions());
    pe->table.reset(Far::PatchTableFactory::Create(*pe->refiner, po));
    if (!pe->table) throw OracleError("PatchTableFactory::Create returned null");
    pe->patchMap.reset(new Far::PatchMap(*pe->table));
    pe->ptex.reset(new Far::PtexIndices(*pe->refiner));
    pe->holes = baseHoles(*pe->refiner);
    pe->points = refinedAndLocalPoints(mesh, *pe->refiner, *pe->table);
    return pe;
}

Far::PatchTableFactory::Options patchOptions(const Args &args) {
    typedef Far::PatchTableFactory::Options PatchOptions;
    PatchOptions po(static_cast<unsigned int>(patchIsolationLevel(args)));
    po.SetEndCapType(PatchOptions::ENDCAP_GREGORY_BASIS);
    po.SetPatchPrecision<double>();
    po.generateVaryingTables = false;
    po.generateVaryingLocalPoints = false;
    // The legacy default turns a smooth (valence-2, EDGE_ONLY) boundary
    // corner into a sharp regular corner patch, which is off by ~1e-7 at the
    // corner even at isolation 10; Bfr never does this.
    po.generateLegacySharpCornerPatches = false;
    // Infinitely sharp interior features (tagged creases and corners) get
    // exact patches instead of being isolated to the last level and
    // end-capped, which was 2.4e-4 off along a sharp crease loop and 3.7e-3
    // at a sharpness-10 corner of a cube even at isolation 10.  On the
    // untagged cages checked (grids under both boundary rules, fins,
    // bowties, degenerate and back-to-back quads) it changed no output bit,
    // and the suite's 1e-12 comparisons stay green, so it is always on.
    po.useInfSharpPatch = true;
    return po;
}

// One buffer: base vertices, each refined level in turn, local points.
std::vector<Point3> refinedAndLocalPoints(const ObjMesh &mesh, const Far::TopologyRefiner &r,
                                          const Far::PatchTable &table) {
    const int numRefined = r.GetNumVerticesTotal();
    std::vector<Point3> points(static_cast<size_t>(numRefined) + table.GetNumLocalPoints());
    std::copy(mesh.positions.begin(), mesh.positions.end(), points.begin());
    Far::PrimvarRefinerReal<double> primvar(r);
    Point3 *src = points.data();
    for (int level = 1; level <= r.GetMaxLevel(); ++level) {
        Point3 *dst = src + r.GetLevel(level - 1).GetNumVertices();
        primvar.Interpolate(level, src, dst);
        src = dst;
    }
    if (table.GetNumLocalPoints() > 0) {
        const Far::StencilTableReal<double> *local = table.GetLocalPointStencilTable<double>();
        if (!local) throw OracleError("patch table has local points but no stencils");
        local->UpdateValues(points.data(), points.data() + numRefined);
    }
    return points;
}

// OpenSubdiv quirk: for a patch inside a sub-face of a non-quad face
// (PatchParam::NonQuadRoot), EvaluateBasis scales the derivative weights by
// 2^depth, although the patch covers 2^-(depth-1) of the sub-face (as
// PatchParam::Normalize uses for the coordinates).  The derivatives it
// returns are therefore twice those with respect to the Ptex (s, t) it was
// given (verified with finite differences of its own positions); halve them.
void evalPatch(const PatchEvaluator &pe, const EvalPoint &p, const SubFacePoint &s,
               EvalResult &r) {
    if (pe.holes[p.face]) {
        setNone(r);
        return;
    }
    const int ptexFace = pe.ptex->GetFaceId(p.face) + s.subFace;
    const Far::PatchTable::PatchHandle *h = pe.patchMap->FindPatch(ptexFace, s.st[0], s.st[1]);
    if (!h) throw OracleError("no patch for point " + describePoint(p) + " of a face that is not a hole");
    // Gregory basis patches have 20 points, B-spline patches 16.
    double wP[20], wDs[20], wDt[20];
    pe.table->EvaluateBasis(*h, s.st[0], s.st[1], wP, wDs, wDt);
    Far::ConstIndexArray cvs = pe.table->GetPatchVertices(*h);
    if (cvs.size() > 20) throw OracleError("unexpected patch with more than 20 points");
    const double dScale = pe.table->GetPatchParam(*h).NonQuadRoot() ? 0.5 : 1.0;
    double P[3] = {0, 0, 0}, Ds[3] = {0, 0, 0}, Dt[3] = {0, 0, 0};
    for (int k = 0; k < cvs.size(); ++k) {
        const double *c = pe.points[cvs[k]].p;
        for (int j = 0; j < 3; ++j) {
            P[j] += wP[k] * c[j];
            Ds[j] += wDs[k] * c[j];
            Dt[j] += wDt[k] * c[j];
        }
    }
    for (int j = 0; j < 3; ++j) {
        Ds[j] *= dScale;
        Dt[j] *= dScale;
        r.v[j] = P[j];
        r.v[3 + j] = Ds[j] * s.duv[0][0] + Dt[j] * s.duv[1][0];
        r.v[6 + j] = Ds[j] * s.duv[0][1] + Dt[j] * s.duv[1][1];
    }
    r.none = false;
}

// Locating a point (sub-face, Ptex coordinates) is per-point work, so the
// timed loop redoes it instead of reusing checkPoints' results.
void evalAllPatch(const PatchEvaluator &pe, const ObjMesh &mesh, const std::vector<EvalPoint> &pts,
                  const std::string &pointsPath, std::vector<EvalResult> &out) {
    for (size_t i = 0; i < pts.size(); ++i) {
        Bfr::Parameterization param(Sdc::SCHEME_CATMARK, mesh.vertsPerFace[pts[i].face]);
        evalPatch(pe, pts[i], locatePoint(param, pts[i], pointsPath), out[i]);
    }
}

// ---- driver

void sinkResults(const std::vector<EvalResult> &r) {
    if (!r.empty()) g_sink = g_sink + r.front().v[0] + r.back().v[8];
}

int printResults(const std::vector<EvalResult> &res) {
    for (const EvalResult &r : res) {
        if (r.none) {
            std::printf("none\n");
            continue;
        }
        std::printf("%.17g", r.v[0]);
        for (int k = 1; k < 9; ++k) std::printf(" %.17g", r.v[k]);
        std::printf("\n");
    }
    return std::fflush(stdout) == 0 ? 0 : 2;
}

double perSecond(size_t n, double seconds) { return seconds > 0.0 ? n / seconds : 0.0; }

// Each rep builds everything from scratch (including a fresh Bfr factory, so
// its internal topology cache starts cold), times it as setup, then times the
// evaluation of every point.  For Bfr, eval_s includes creating each face's
// Surface and patch points on first use; eval_cached_s then re-evaluates all
// points with those surfaces already built, timing Surface::Evaluate only.
int benchEval(const ObjMesh &mesh, const Args &args, const std::vector<EvalPoint> &pts) {
    std::vector<double> setup, eval, evalCached;
    std::vector<EvalResult> out(pts.size());
    const std::vector<double> meshPoints = flatPositions(mesh);
    for (int rep = 0; rep < args.reps; ++rep) {
        Clock::time_point t0 = Clock::now();
        if (args.method == "bfr") {
            RefinerPtr refiner = createRefiner(mesh, args);
            BfrFactory factory(*refiner, bfrOptions(args));
            const std::vector<bool> holes = baseHoles(*refiner);
            setup.push_back(secondsSince(t0));

            BfrCache cache(mesh.vertsPerFace.size());
            t0 = Clock::now();
            evalAllBfr(factory, meshPoints, holes, cache, pts, out);
            eval.push_back(secondsSince(t0));
            sinkResults(out);

            t0 = Clock::now();
            evalAllBfr(factory, meshPoints, holes, cache, pts, out);
            evalCached.push_back(secondsSince(t0));
            sinkResults(out);
        } else {
            std::unique_ptr<PatchEvaluator> pe = buildPatchEvaluator(mesh, args);
            setup.push_back(secondsSince(t0));
            t0 = Clock::now();
            evalAllPatch(*pe, mesh, pts, args.pointsPath, out);
            eval.push_back(secondsSince(t0));
            sinkResults(out);
        }
    }
    const double setupS = median(setup), evalS = median(eval);
    std::printf("{\"method\": \"%s\", \"setup_s\": %.9g, \"eval_s\": %.9g, ", args.method.c_str(),
                setupS, evalS);
    if (args.method == "bfr") {
        const BfrFactory::Options o = bfrOptions(args);
        const double cachedS = median(evalCached);
        std::printf("\"eval_cached_s\": %.9g, \"points_per_s_cached\": %.9g, "
                    "\"approx_level_smooth\": %d, \"approx_level_sharp\": %d, ",
                    cachedS, perSecond(pts.size(), cachedS), o.GetApproxLevelSmooth(),
                    o.GetApproxLevelSharp());
    } else {
        std::printf("\"isolation_level\": %d, ", patchIsolationLevel(args));
    }
    std::printf("\"points\": %zu, \"points_per_s\": %.9g, \"reps\": %d, \"precision\": \"double\"}\n",
                pts.size(), perSecond(pts.size(), evalS), args.reps);
    return std::fflush(stdout) == 0 ? 0 : 2;
}

int runEval(const ObjMesh &mesh, const Args &args) {
    const std::vector<EvalPoint> pts = readPoints(args.pointsPath);
    checkPoints(mesh, pts, args.pointsPath);
    if (args.reps > 0) return benchEval(mesh, args, pts);

    std::vector<EvalResult> out(pts.size());
    if (args.method == "bfr") {
        RefinerPtr refiner = createRefiner(mesh, args);
        BfrFactory factory(*refiner, bfrOptions(args));
        BfrCache cache(mesh.vertsPerFace.size());
        evalAllBfr(factory, flatPositions(mesh), baseHoles(*refiner), cache, pts, out);
    } else {
        std::unique_ptr<PatchEvaluator> pe = buildPatchEvaluator(mesh, args);
        evalAllPatch(*pe, mesh, pts, args.pointsPath, out);
    }
    return printResults(out);
}

// ------------------------------------------------------------------ fvar ---
//
// Per level L = 1..N (each from a refiner refined exactly L levels, since
// LimitFaceVarying only works on the last level):
//   fvlevel L NF
//   fp n x0 y0 z0 .. x(n-1) ..     then for each refined face its corners' positions
//   fv n u0 v0 .. u(n-1) v(n-1)    and their values (NF pairs of lines)
//   fl n u0 v0 ..                  NF lines: LimitFaceVarying of those values
//   holes K f1 .. fK               the refined faces that are holes
// With --points, after the levels, one "u v du_u du_v dv_u dv_v" line per
// point (or "none" on a hole), from face-varying patches of an adaptive patch
// table (isolation 10, smooth face-varying patches, not the legacy linear ones).

void requireUvs(const ObjMesh &mesh) {
    if (mesh.faceUvs.empty()) throw OracleError("fvar needs texture coordinates (f v/t corners)");
}

std::vector<std::vector<Point3> > fvarLevels(const Far::TopologyRefiner &r, const ObjMesh &mesh) {
    std::vector<std::vector<Point3> > values(r.GetMaxLevel() + 1);
    values[0] = mesh.uvs;
    Far::PrimvarRefinerReal<double> primvar(r);
    for (int level = 1; level <= r.GetMaxLevel(); ++level) {
        values[level].resize(r.GetLevel(level).GetNumFVarValues(0));
        primvar.InterpolateFaceVarying(level, values[level - 1], values[level], 0);
    }
    return values;
}

void printFaceValues(const char *tag, const Far::TopologyLevel &tl, int f,
                     const std::vector<Point3> &values) {
    Far::ConstIndexArray fv = tl.GetFaceFVarValues(f, 0);
    std::printf("%s %d", tag, fv.size());
    for (int k = 0; k < fv.size(); ++k)
        std::printf(" %.17g %.17g", values[fv[k]].p[0], values[fv[k]].p[1]);
    std::printf("\n");
}

void printFvarLevel(const Far::TopologyRefiner &r, const std::vector<Point3> &values,
                    const std::vector<Point3> &positions) {
    const int level = r.GetMaxLevel();
    const Far::TopologyLevel &tl = r.GetLevel(level);
    std::printf("fvlevel %d %d\n", level, tl.GetNumFaces());
    for (int f = 0; f < tl.GetNumFaces(); ++f) {
        Far::ConstIndexArray fv = tl.GetFaceVertices(f);
        std::printf("fp %d", fv.size());
        for (int k = 0; k < fv.size(); ++k)
            std::printf(" %.17g %.17g %.17g", positions[fv[k]].p[0], positions[fv[k]].p[1],
                        positions[fv[k]].p[2]);
        std::printf("\n");
        printFaceValues("fv", tl, f, values);
    }
    std::vector<Point3> limit(values.size());
    Far::PrimvarRefinerReal<double>(r).LimitFaceVarying(values, limit, 0);
    for (int f = 0; f < tl.GetNumFaces(); ++f) printFaceValues("fl", tl, f, limit);
    std::vector<int> holes;
    for (int f = 0; f < tl.GetNumFaces(); ++f)
        if (tl.IsFaceHole(f)) holes.push_back(f);
    std::printf("holes %d", static_cast<int>(holes.size()));
    for (int f : holes) std::printf(" %d", f);
    std::printf("\n");
}

void evalFvarPatch(const ObjMesh &mesh, const Args &args, const std::vector<EvalPoint> &pts,
                   std::vector<EvalResult> &out) {
    RefinerPtr refiner = createRefiner(mesh, args);
    Far::PatchTableFactory::Options po = patchOptions(args);
    po.generateFVarTables = true;
    po.generateFVarLegacyLinearPatches = false;
    po.SetFVarPatchPrecision<double>();
    Far::TopologyRefiner::AdaptiveOptions ao = po.GetRefineAdaptiveOptions();
    ao.considerFVarChannels = true;
    refiner->RefineAdaptive(ao);
    std::unique_ptr<Far::PatchTable> table(Far::PatchTableFactory::Create(*refiner, po));
    if (!table) throw OracleError("PatchTableFactory::Create returned null");
    Far::PatchMap patchMap(*table);
    Far::PtexIndices ptex(*refiner);
    const std::vector<bool> holes = baseHoles(*refiner);
    // All levels' values in one buffer, then the face-varying local points.
    std::vector<std::vector<Point3> > levels = fvarLevels(*refiner, mesh);
    std::vector<Point3> values;
    for (const std::vector<Point3> &l : levels) values.insert(values.end(), l.begin(), l.end());
    const size_t refined = values.size();
    values.resize(refined + table->GetNumLocalPointsFaceVarying(0));
    if (table->GetNumLocalPointsFaceVarying(0) > 0) {
        const Far::StencilTableReal<double> *local =
            table->GetLocalPointFaceVaryingStencilTable<double>(0);
        if (!local) throw OracleError("patch table has face-varying local points but no stencils");
        local->UpdateValues(values.data(), values.data() + refined);
    }
    for (size_t i = 0; i < pts.size(); ++i) {
        const EvalPoint &p = pts[i];
        if (holes[p.face]) {
            setNone(out[i]);
            continue;
        }
        Bfr::Parameterization param(Sdc::SCHEME_CATMARK, mesh.vertsPerFace[p.face]);
        const SubFacePoint s = locatePoint(param, p, args.pointsPath);
        const Far::PatchTable::PatchHandle *h =
            patchMap.FindPatch(ptex.GetFaceId(p.face) + s.subFace, s.st[0], s.st[1]);
        if (!h) throw OracleError("no patch for point " + describePoint(p));
        double wP[20], wDs[20], wDt[20];
        table->EvaluateBasisFaceVarying(*h, s.st[0], s.st[1], wP, wDs, wDt, 0, 0, 0, 0);
        Far::ConstIndexArray cvs = table->GetPatchFVarValues(*h, 0);
        if (cvs.size() > 20) throw OracleError("unexpected face-varying patch of more than 20 points");
        const double dScale = table->GetPatchFVarPatchParam(*h, 0).NonQuadRoot() ? 0.5 : 1.0;
        double P[2] = {0, 0}, Ds[2] = {0, 0}, Dt[2] = {0, 0};
        for (int k = 0; k < cvs.size(); ++k) {
            const double *c = values[cvs[k]].p;
            for (int j = 0; j < 2; ++j) {
                P[j] += wP[k] * c[j];
                Ds[j] += wDs[k] * c[j] * dScale;
                Dt[j] += wDt[k] * c[j] * dScale;
            }
        }
        EvalResult &r = out[i];
        std::fill(r.v, r.v + 9, 0.0);
        for (int j = 0; j < 2; ++j) {
            r.v[j] = P[j];
            r.v[3 + j] = Ds[j] * s.duv[0][0] + Dt[j] * s.duv[1][0];
            r.v[6 + j] = Ds[j] * s.duv[0][1] + Dt[j] * s.duv[1][1];
        }
        r.none = false;
    }
}

int runFvar(const ObjMesh &mesh, const Args &args) {
    requireUvs(mesh);
    for (int level = 1; level <= args.levels; ++level) {
        RefinerPtr refiner = buildRefiner(mesh, args, level);
        LevelPositions lp = allocateLevels(*refiner, mesh);
        interpolateAllLevels(*refiner, lp);
        printFvarLevel(*refiner, fvarLevels(*refiner, mesh)[level], lp[level]);
    }
    if (!args.pointsPath.empty()) {
        const std::vector<EvalPoint> pts = readPoints(args.pointsPath);
        checkPoints(mesh, pts, args.pointsPath);
        std::vector<EvalResult> out(pts.size());
        evalFvarPatch(mesh, args, pts, out);
        for (const EvalResult &r : out) {
            if (r.none) std::printf("none\n");
            else std::printf("%.17g %.17g %.17g %.17g %.17g %.17g\n", r.v[0], r.v[1], r.v[3], r.v[4],
                             r.v[6], r.v[7]);
        }
    }
    return std::fflush(stdout) == 0 ? 0 : 2;
}

// ---------------------------------------------------------------- memory ---
//
// What building the patch table of "eval --method patch" costs in memory:
// the growth of the peak resident set (VmHWM) over the resident set before
// the build.  Writing "5" to /proc/self/clear_refs resets VmHWM to the
// current VmRSS, so the peak belongs to this build alone; where that file
// cannot be written (not Linux, or no permission) the peak since process
// start is used instead and "clear_refs" is false.  The refiner, its
// adaptive refinement and the table stay alive until the peak is read; the
// refined and end-cap local points an evaluation also needs are added after
// it and reported apart ("with_points_...").  Only the first rep's memory is
// reported: later ones reuse heap pages the first freed.  Times are medians.

struct ProcStatus {
    long rssBytes, hwmBytes;
};

ProcStatus readProcStatus() {
    std::ifstream in("/proc/self/status");
    if (!in) throw OracleError("cannot read /proc/self/status (Linux only)");
    ProcStatus s = {-1, -1};
    std::string key;
    long kb = 0;
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream ls(line);
        if (!(ls >> key >> kb)) continue;
        if (key == "VmRSS:") s.rssBytes = kb * 1024;
        else if (key == "VmHWM:") s.hwmBytes = kb * 1024;
    }
    if (s.rssBytes < 0 || s.hwmBytes < 0)
        throw OracleError("/proc/self/status has no VmRSS or VmHWM line");
    return s;
}

bool resetPeakRss() {
    std::FILE *f = std::fopen("/proc/self/clear_refs", "w");
    if (!f) return false;
    const bool wrote = std::fputs("5", f) >= 0;
    return std::fclose(f) == 0 && wrote;
}

struct MemorySample {
    double seconds, withPointsSeconds;
    long baseline, peak, peakWithPoints;
    bool clearRefs;
    int refinedVertices, patches, localPoints, maxLevel;
};

MemorySample memoryOnce(const ObjMesh &mesh, const Args &args) {
    MemorySample m;
    m.clearRefs = resetPeakRss();
    m.baseline = readProcStatus().rssBytes;
    Clock::time_point t0 = Clock::now();
    RefinerPtr refiner = createRefiner(mesh, args);
    const Far::PatchTableFactory::Options po = patchOptions(args);
    refiner->RefineAdaptive(po.GetRefineAdaptiveOptions());
    std::unique_ptr<Far::PatchTable> table(Far::PatchTableFactory::Create(*refiner, po));
    if (!table) throw OracleError("PatchTableFactory::Create returned null");
    m.seconds = secondsSince(t0);
    m.peak = readProcStatus().hwmBytes;
    std::vector<Point3> points = refinedAndLocalPoints(mesh, *refiner, *table);
    m.withPointsSeconds = secondsSince(t0);
    m.peakWithPoints = readProcStatus().hwmBytes;
    sinkPoints(points);
    m.refinedVertices = refiner->GetNumVerticesTotal();
    m.maxLevel = refiner->GetMaxLevel();
    m.patches = table->GetNumPatchesTotal();
    m.localPoints = table->GetNumLocalPoints();
    return m;
}

int runMemory(const ObjMesh &mesh, const Args &args) {
    std::vector<double> build, withPoints;
    MemorySample first = MemorySample();
    for (int rep = 0; rep < args.reps; ++rep) {
        const MemorySample m = memoryOnce(mesh, args);
        if (rep == 0) first = m;
        build.push_back(m.seconds);
        withPoints.push_back(m.withPointsSeconds);
    }
    std::printf("{\"peak_rss_delta_bytes\": %ld, \"seconds\": %.9g, "
                "\"with_points_peak_rss_delta_bytes\": %ld, \"with_points_seconds\": %.9g, "
                "\"baseline_rss_bytes\": %ld, \"clear_refs\": %s, \"isolation_level\": %d, "
                "\"max_level\": %d, \"refined_vertices\": %d, \"patches\": %d, "
                "\"local_points\": %d, \"end_caps\": \"gregory-basis\", \"reps\": %d}\n",
                first.peak - first.baseline, median(build), first.peakWithPoints - first.baseline,
                median(withPoints), first.baseline, first.clearRefs ? "true" : "false",
                patchIsolationLevel(args), first.maxLevel, first.refinedVertices, first.patches,
                first.localPoints, args.reps);
    return std::fflush(stdout) == 0 ? 0 : 2;
}

// ----------------------------------------------------------------- param ---

// Bfr's (u, v) layout of an N-gon under Catmull-Clark: "i u v" for each
// corner vertex, then "center u v".
int runParam(const Args &args) {
    Bfr::Parameterization param(Sdc::SCHEME_CATMARK, args.faceSize);
    if (!param.IsValid())
        throw OracleError("no Bfr parameterization for face size " + std::to_string(args.faceSize));
    double uv[2];
    for (int i = 0; i < args.faceSize; ++i) {
        param.GetVertexCoord(i, uv);
        std::printf("%d %.17g %.17g\n", i, uv[0], uv[1]);
    }
    param.GetCenterCoord(uv);
    std::printf("center %.17g %.17g\n", uv[0], uv[1]);
    return std::fflush(stdout) == 0 ? 0 : 2;
}

}  // namespace

int main(int argc, char **argv) {
    Far::SetErrorCallback(onOsdError);
    Far::SetWarningCallback(onOsdWarning);
    try {
        Args args = parseArgs(argc, argv);
        if (args.mode == "param") return runParam(args);
        ObjMesh mesh = readObj(args.path);
        if (args.mode == "eval") return runEval(mesh, args);
        if (args.mode == "memory") return runMemory(mesh, args);
        if (args.mode == "fvar") return runFvar(mesh, args);
        return args.mode == "refine" ? runRefine(mesh, args) : runBench(mesh, args);
    } catch (const std::exception &e) {
        std::fflush(stdout);
        std::fprintf(stderr, "osd_oracle: %s\n", e.what());
        return 2;
    }
}
