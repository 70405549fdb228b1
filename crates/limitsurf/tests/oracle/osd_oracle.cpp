// OpenSubdiv reference oracle for the limitsurf test-suite.
//
//   osd_oracle refine MESH.obj --levels N [--boundary edge-only|edge-and-corner]
//   osd_oracle bench  MESH.obj --levels N --reps R [--boundary ...]
//
// "refine" prints, for every level 1..N, the refined positions, faces and the
// limit position/tangents of that level's vertices (see printLevel).  "bench"
// prints one JSON line of median timings.  Any usage, input or OpenSubdiv
// error is reported on stderr with exit status 2, so the Rust harness can tell
// "oracle rejected the input" apart from a crash.
//
// Build: g++ -O2 -std=c++14 osd_oracle.cpp -o osd_oracle -losdCPU

#include <opensubdiv/far/primvarRefiner.h>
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

int parsePositiveInt(const char *flag, const char *value, int maxValue) {
    char *end = nullptr;
    long v = std::strtol(value, &end, 10);
    if (*value == '\0' || *end != '\0' || v < 1 || v > maxValue)
        throw OracleError(std::string(flag) + " expects an integer in 1.." +
                          std::to_string(maxValue) + ", got '" + value + "'");
    return static_cast<int>(v);
}

Sdc::Options::VtxBoundaryInterpolation parseBoundary(const std::string &s) {
    if (s == "edge-only") return Sdc::Options::VTX_BOUNDARY_EDGE_ONLY;
    if (s == "edge-and-corner") return Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER;
    throw OracleError("--boundary expects edge-only or edge-and-corner, got '" + s + "'");
}

const char *USAGE =
    "usage: osd_oracle refine MESH.obj --levels N [--boundary edge-only|edge-and-corner]\n"
    "       osd_oracle bench  MESH.obj --levels N --reps R [--boundary ...]";

Args parseArgs(int argc, char **argv) {
    if (argc < 3) throw OracleError(USAGE);
    Args a;
    a.mode = argv[1];
    a.path = argv[2];
    if (a.mode != "refine" && a.mode != "bench") throw OracleError(USAGE);
    for (int i = 3; i < argc; i += 2) {
        std::string flag = argv[i];
        if (i + 1 >= argc) throw OracleError(flag + " needs a value\n" + USAGE);
        // UniformOptions and the stencil factory store the level in 4 bits.
        if (flag == "--levels") a.levels = parsePositiveInt("--levels", argv[i + 1], 15);
        else if (flag == "--reps") a.reps = parsePositiveInt("--reps", argv[i + 1], 1000000);
        else if (flag == "--boundary") a.boundary = parseBoundary(argv[i + 1]);
        else throw OracleError("unknown option '" + flag + "'\n" + USAGE);
    }
    if (a.levels < 0) throw OracleError(std::string("--levels is required\n") + USAGE);
    if (a.mode == "bench" && a.reps < 0) throw OracleError(std::string("--reps is required\n") + USAGE);
    if (a.mode == "refine" && a.reps >= 0) throw OracleError("--reps only applies to bench");
    return a;
}

// ------------------------------------------------------------ refinement ---

RefinerPtr buildRefiner(const ObjMesh &mesh, const Args &args, int levels) {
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

}  // namespace

int main(int argc, char **argv) {
    Far::SetErrorCallback(onOsdError);
    Far::SetWarningCallback(onOsdWarning);
    try {
        Args args = parseArgs(argc, argv);
        ObjMesh mesh = readObj(args.path);
        return args.mode == "refine" ? runRefine(mesh, args) : runBench(mesh, args);
    } catch (const std::exception &e) {
        std::fflush(stdout);
        std::fprintf(stderr, "osd_oracle: %s\n", e.what());
        return 2;
    }
}
