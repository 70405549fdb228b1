// OpenSubdiv reference oracle for the limitsurf test-suite.
//
//   osd_oracle refine MESH.obj --levels N [--boundary edge-only|edge-and-corner]
//   osd_oracle bench  MESH.obj --levels N --reps R [--boundary ...]
//   osd_oracle eval   MESH.obj --points FILE [--boundary ...] [--method bfr|patch]
//                     [--level N] [--reps R]
//   osd_oracle param  N
//
// "refine" prints, for every level 1..N, the refined positions, faces and the
// limit position/tangents of that level's vertices (see printLevel).  "bench"
// prints one JSON line of median timings.  "eval" evaluates the limit surface
// (position and first derivatives) at "face u v" points, through Bfr or
// through a Far patch table (see runEval).  "param" prints Bfr's
// parameterization of an N-gon (see runParam).  Any usage, input or OpenSubdiv
// error is reported on stderr with exit status 2, so the Rust harness can tell
// "oracle rejected the input" apart from a crash.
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

struct ObjMesh {
    std::vector<Point3> positions;
    std::vector<int> vertsPerFace;
    std::vector<Far::Index> faceVerts;
};

struct Args {
    std::string mode;
    std::string path;
    int levels = -1;
    int reps = -1;
    Sdc::Options::VtxBoundaryInterpolation boundary = Sdc::Options::VTX_BOUNDARY_EDGE_ONLY;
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

void onOsdWarning(const char *message) {
    std::fprintf(stderr, "OpenSubdiv warning: %s\n", message);
}

// ---------------------------------------------------------------- input ---

// Face tokens may be "i", "i/t" or "i/t/n"; only the vertex index matters.
// Negative indices are OBJ's "relative to the end" form.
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

void parseFaceLine(std::istringstream &ls, ObjMesh &mesh, int lineNo) {
    std::string tok;
    int n = 0;
    while (ls >> tok) {
        mesh.faceVerts.push_back(parseFaceIndex(tok, mesh.positions.size(), lineNo));
        ++n;
    }
    if (n < 3)
        throw OracleError("line " + std::to_string(lineNo) + ": face with fewer than 3 vertices");
    mesh.vertsPerFace.push_back(n);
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
    }
    if (mesh.vertsPerFace.empty()) throw OracleError("'" + path + "' has no faces");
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

Sdc::Options::VtxBoundaryInterpolation parseBoundary(const std::string &s) {
    if (s == "edge-only") return Sdc::Options::VTX_BOUNDARY_EDGE_ONLY;
    if (s == "edge-and-corner") return Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER;
    throw OracleError("--boundary expects edge-only or edge-and-corner, got '" + s + "'");
}

const char *USAGE =
    "usage: osd_oracle refine MESH.obj --levels N [--boundary edge-only|edge-and-corner]\n"
    "       osd_oracle bench  MESH.obj --levels N --reps R [--boundary ...]\n"
    "       osd_oracle eval   MESH.obj --points FILE [--boundary ...] [--method bfr|patch]\n"
    "                         [--level N] [--reps R]\n"
    "       osd_oracle param  N";

// Flags each mode accepts; anything else is a usage error, so a typo or a
// flag meant for another mode can never be silently ignored.
bool flagAllowed(const std::string &mode, const std::string &flag) {
    if (flag == "--boundary") return true;
    if (mode == "refine") return flag == "--levels";
    if (mode == "bench") return flag == "--levels" || flag == "--reps";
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
    if (a.mode != "refine" && a.mode != "bench" && a.mode != "eval") throw OracleError(USAGE);
    for (int i = 3; i < argc; i += 2) {
        std::string flag = argv[i];
        if (!flagAllowed(a.mode, flag))
            throw OracleError("unknown option '" + flag + "' for " + a.mode + "\n" + USAGE);
        if (i + 1 >= argc) throw OracleError(flag + " needs a value\n" + USAGE);
        // UniformOptions and the stencil factory store the level in 4 bits.
        if (flag == "--levels") a.levels = parsePositiveInt("--levels", argv[i + 1], 15);
        else if (flag == "--reps")
            a.reps = parseIntInRange("--reps", argv[i + 1], a.mode == "eval" ? 0 : 1, 1000000);
        else if (flag == "--boundary") a.boundary = parseBoundary(argv[i + 1]);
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
    if (a.levels < 0) throw OracleError(std::string("--levels is required\n") + USAGE);
    if (a.mode == "bench" && a.reps < 0) throw OracleError(std::string("--reps is required\n") + USAGE);
    return a;
}

// ------------------------------------------------------------ refinement ---

// The unrefined base mesh; every mode derives its refiner from this.
RefinerPtr createRefiner(const ObjMesh &mesh, const Args &args) {
    Sdc::Options sdc;
    sdc.SetVtxBoundaryInterpolation(args.boundary);
    sdc.SetCreasingMethod(Sdc::Options::CREASE_UNIFORM);
    sdc.SetTriangleSubdivision(Sdc::Options::TRI_SUB_CATMARK);

    Far::TopologyDescriptor desc;
    desc.numVertices = static_cast<int>(mesh.positions.size());
    desc.numFaces = static_cast<int>(mesh.vertsPerFace.size());
    desc.numVertsPerFace = mesh.vertsPerFace.data();
    desc.vertIndicesPerFace = mesh.faceVerts.data();

    typedef Far::TopologyRefinerFactory<Far::TopologyDescriptor> Factory;
    RefinerPtr refiner(Factory::Create(desc, Factory::Options(Sdc::SCHEME_CATMARK, sdc)));
    if (!refiner) throw OracleError("OpenSubdiv rejected the mesh topology");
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

// One result row: P, dP/du, dP/dv.
struct EvalResult {
    double v[9];
};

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
}

std::vector<double> flatPositions(const ObjMesh &mesh) {
    std::vector<double> flat;
    flat.reserve(3 * mesh.positions.size());
    for (const Point3 &p : mesh.positions) flat.insert(flat.end(), p.p, p.p + 3);
    return flat;
}

void evalAllBfr(const BfrFactory &factory, const std::vector<double> &meshPoints, BfrCache &cache,
                const std::vector<EvalPoint> &pts, std::vector<EvalResult> &out) {
    for (size_t i = 0; i < pts.size(); ++i)
        evalBfr(bfrFace(factory, meshPoints, cache, pts[i].face), pts[i].uv, out[i]);
}

// ---- Far patch table

struct PatchEvaluator {
    RefinerPtr refiner;
    std::unique_ptr<Far::PatchTable> table;
    std::unique_ptr<Far::PatchMap> patchMap;
    std::unique_ptr<Far::PtexIndices> ptex;
    std::vector<Point3> points;  // all refined levels, then the end-cap local points
};

int patchIsolationLevel(const Args &args) { return args.level > 0 ? args.level : 10; }

std::unique_ptr<PatchEvaluator> buildPatchEvaluator(const ObjMesh &mesh, const Args &args) {
    std::unique_ptr<PatchEvaluator> pe(new PatchEvaluator);
    pe->refiner = createRefiner(mesh, args);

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
    pe->refiner->RefineAdaptive(po.GetRefineAdaptiveOptions());
    pe->table.reset(Far::PatchTableFactory::Create(*pe->refiner, po));
    if (!pe->table) throw OracleError("PatchTableFactory::Create returned null");
    pe->patchMap.reset(new Far::PatchMap(*pe->table));
    pe->ptex.reset(new Far::PtexIndices(*pe->refiner));

    // One buffer: base vertices, each refined level in turn, local points.
    const Far::TopologyRefiner &r = *pe->refiner;
    const int numRefined = r.GetNumVerticesTotal();
    pe->points.resize(static_cast<size_t>(numRefined) + pe->table->GetNumLocalPoints());
    std::copy(mesh.positions.begin(), mesh.positions.end(), pe->points.begin());
    Far::PrimvarRefinerReal<double> primvar(r);
    Point3 *src = pe->points.data();
    for (int level = 1; level <= r.GetMaxLevel(); ++level) {
        Point3 *dst = src + r.GetLevel(level - 1).GetNumVertices();
        primvar.Interpolate(level, src, dst);
        src = dst;
    }
    if (pe->table->GetNumLocalPoints() > 0) {
        const Far::StencilTableReal<double> *local = pe->table->GetLocalPointStencilTable<double>();
        if (!local) throw OracleError("patch table has local points but no stencils");
        local->UpdateValues(pe->points.data(), pe->points.data() + numRefined);
    }
    return pe;
}

// OpenSubdiv quirk: for a patch inside a sub-face of a non-quad face
// (PatchParam::NonQuadRoot), EvaluateBasis scales the derivative weights by
// 2^depth, although the patch covers 2^-(depth-1) of the sub-face (as
// PatchParam::Normalize uses for the coordinates).  The derivatives it
// returns are therefore twice those with respect to the Ptex (s, t) it was
// given (verified with finite differences of its own positions); halve them.
void evalPatch(const PatchEvaluator &pe, const EvalPoint &p, const SubFacePoint &s,
               EvalResult &r) {
    const int ptexFace = pe.ptex->GetFaceId(p.face) + s.subFace;
    const Far::PatchTable::PatchHandle *h = pe.patchMap->FindPatch(ptexFace, s.st[0], s.st[1]);
    if (!h) throw OracleError("no patch for point " + describePoint(p));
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
            setup.push_back(secondsSince(t0));

            BfrCache cache(mesh.vertsPerFace.size());
            t0 = Clock::now();
            evalAllBfr(factory, meshPoints, cache, pts, out);
            eval.push_back(secondsSince(t0));
            sinkResults(out);

            t0 = Clock::now();
            evalAllBfr(factory, meshPoints, cache, pts, out);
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
        evalAllBfr(factory, flatPositions(mesh), cache, pts, out);
    } else {
        std::unique_ptr<PatchEvaluator> pe = buildPatchEvaluator(mesh, args);
        evalAllPatch(*pe, mesh, pts, args.pointsPath, out);
    }
    return printResults(out);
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
        return args.mode == "refine" ? runRefine(mesh, args) : runBench(mesh, args);
    } catch (const std::exception &e) {
        std::fflush(stdout);
        std::fprintf(stderr, "osd_oracle: %s\n", e.what());
        return 2;
    }
}
