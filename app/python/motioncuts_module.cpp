// SPDX-License-Identifier: MIT
// The `motioncuts` Python module: load a clip, segment it, and get at the features and the
// similarity graph W the segmentation uses, as numpy arrays and scipy.sparse matrices.
//
// Every call that does core work releases the GIL; the core's progress callback takes it back
// briefly (at most every 50 ms) to check for Ctrl-C and to call a Python `progress=`.
#include "core/engine/result_export.h"
#include "core/engine/segmentation_engine.h"
#include "core/eval/cut_evaluation.h"
#include "core/features/feature_extractor.h"
#include "core/io/clip_loader.h"
#include "core/io/cuts_writer.h"
#include "core/io/ground_truth_reader.h"
#include "core/io/parse_error.h"
#include "core/skeleton/clip_conventions.h"
#include "core/skeleton/forward_kinematics.h"

#include <pybind11/eval.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace py = pybind11;
using namespace py::literals;

namespace motioncuts::python {

namespace {

// ---------------------------------------------------------------------------------------
// Text and paths. The core's strings are bytes: file names as the file system spells them,
// names and messages as the files wrote them. Python gets str that never fails to decode.

/// Message or name text: UTF-8, with undecodable bytes shown as \xNN.
py::str text(const std::string& s)
{
    PyObject* object = PyUnicode_DecodeUTF8(s.data(), Py_ssize_t(s.size()), "backslashreplace");
    if (!object)
        throw py::error_already_set();
    return py::reinterpret_steal<py::str>(object);
}

/// A path as os.fsdecode gives it (undecodable bytes as surrogates, so it round-trips).
py::object pathText(const std::string& s)
{
    return py::module_::import("os").attr("fsdecode")(py::bytes(s));
}

/// str, bytes or os.PathLike -> the file system's bytes.
std::string fsPath(const py::handle& path)
{
    return py::module_::import("os").attr("fsencode")(path).cast<std::string>();
}

std::string joined(const std::vector<std::string>& names)
{
    std::string out;
    for (const std::string& name : names)
        out += (out.empty() ? "" : ", ") + name;
    return out;
}

// ---------------------------------------------------------------------------------------
// Exceptions: ParseError keeps its "path:line:column: message" text and gains attributes.

py::handle g_parseErrorType;
py::handle g_cancelledType;

void setParseError(const ParseError& e)
{
    const py::object error = py::reinterpret_borrow<py::object>(g_parseErrorType)(
        text(e.what()), pathText(e.path()), e.line(), e.column(), text(e.message()));
    PyErr_SetObject(g_parseErrorType.ptr(), error.ptr());
}

void translateException(std::exception_ptr pointer)
{
    try {
        if (pointer)
            std::rethrow_exception(pointer);
    } catch (const ParseError& e) {
        try {
            setParseError(e);
        } catch (py::error_already_set& failed) {
            failed.restore(); // building the exception failed: raise why
        }
    } catch (const std::invalid_argument& e) {
        PyErr_SetObject(PyExc_ValueError, text(e.what()).ptr());
    } catch (const OperationCancelled&) {
        PyErr_SetString(g_cancelledType.ptr(), "cancelled");
    } catch (const std::filesystem::filesystem_error& e) {
        PyErr_SetObject(PyExc_OSError, text(e.what()).ptr());
    } catch (const std::runtime_error& e) {
        PyErr_SetObject(PyExc_RuntimeError, text(e.what()).ptr());
    }
}

/// A missing file is FileNotFoundError (an OSError, errno ENOENT) naming the path.
void requireFile(const py::handle& path, const std::string& bytes)
{
    std::error_code ec;
    if (!std::filesystem::exists(bytes, ec)) {
        py::object error = py::module_::import("builtins").attr("FileNotFoundError")(
            py::module_::import("errno").attr("ENOENT"), "No such file or directory", py::module_::import("os").attr("fsdecode")(path));
        PyErr_SetObject(error.get_type().ptr(), error.ptr());
        throw py::error_already_set();
    }
}

// ---------------------------------------------------------------------------------------
// Progress: the GIL is released while the core runs; this takes it back now and then.

class ProgressBridge {
public:
    explicit ProgressBridge(py::object callback)
        : m_callback(std::move(callback))
    {
    }

    /// The core-side callback; valid while this object lives. Called without the GIL.
    ProgressCallback callback()
    {
        return [this](double fraction) { return report(fraction); };
    }

    /// With the GIL held, after the run: raises what the callback met (Ctrl-C, an exception
    /// in `progress`), or motioncuts.Cancelled when `progress` returned False.
    void raiseIfStopped()
    {
        if (m_error) {
            m_error->restore();
            m_error.reset();
            throw py::error_already_set();
        }
        if (m_cancelled)
            throw OperationCancelled{};
    }

private:
    bool report(double fraction)
    {
        using Clock = std::chrono::steady_clock;
        const auto now = Clock::now();
        if (now - m_last < std::chrono::milliseconds(50) && fraction < 1.0)
            return true;
        m_last = now;
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) {
            m_error.emplace();
            return false;
        }
        if (m_callback.is_none())
            return true;
        try {
            const py::object answer = m_callback(fraction);
            if (!answer.is_none() && !answer.cast<bool>()) {
                m_cancelled = true;
                return false;
            }
        } catch (py::error_already_set& e) {
            m_error.emplace(std::move(e));
            return false;
        }
        return true;
    }

    py::object m_callback;
    std::optional<py::error_already_set> m_error;
    bool m_cancelled = false;
    std::chrono::steady_clock::time_point m_last = std::chrono::steady_clock::now();
};

// ---------------------------------------------------------------------------------------
// Clip

/// A loaded clip and the engine that caches its features and graphs between calls (a K
/// change reuses W; results never depend on the cache). The engine serialises its calls.
struct PyClip {
    std::shared_ptr<const Clip> clip;
    std::shared_ptr<SegmentationEngine> engine;

    explicit PyClip(Clip loaded)
        : clip(std::make_shared<const Clip>(std::move(loaded)))
        , engine(std::make_shared<SegmentationEngine>(clip, SegmentationEngine::Caching::Interactive))
    {
    }
    const Motion& motion() const { return clip->motion; }
};

std::shared_ptr<PyClip> load(const py::object& path, const py::object& asf, double fps, const std::optional<std::string>& units,
                             const std::optional<std::string>& up)
{
    const std::string bytes = fsPath(path);
    requireFile(path, bytes);
    if (!(fps > 0.0) || !std::isfinite(fps))
        throw std::invalid_argument("fps must be a positive number, got " + std::to_string(fps));
    ClipLoadOptions options;
    options.amcFps = fps;
    if (!asf.is_none()) {
        options.skeletonPath = fsPath(asf);
        requireFile(asf, options.skeletonPath);
    }
    if (units) {
        options.metresPerUnit = metresPerUnitFromName(*units);
        if (!options.metresPerUnit)
            throw std::invalid_argument("units must be 'm', 'cm', 'in' or 'mm', got '" + *units + "'");
    }
    if (up) {
        options.up = upAxisFromName(*up);
        if (!options.up)
            throw std::invalid_argument("up must be 'y' or 'z', got '" + *up + "'");
    }
    Clip clip;
    {
        py::gil_scoped_release release;
        try {
            clip = loadClip(bytes, options);
        } catch (const ParseError& e) {
            // The core's hint names the command-line option; here it is a keyword.
            const std::string cliHint = "; pass --asf";
            std::string message = e.message();
            if (message.size() >= cliHint.size() && message.compare(message.size() - cliHint.size(), cliHint.size(), cliHint) == 0) {
                message.replace(message.size() - cliHint.size(), cliHint.size(), "; pass asf=");
                throw ParseError(e.path(), e.line(), e.column(), message);
            }
            throw;
        }
    }
    return std::make_shared<PyClip>(std::move(clip));
}

/// Joint tips of every frame, (frames, joints, 3) float64 in metres with Y up, owning the
/// core's buffer (no copy).
py::array positions(const PyClip& self)
{
    auto trajectories = std::make_unique<JointTrajectories>();
    {
        py::gil_scoped_release release;
        const ForwardKinematics kinematics(self.clip->skeleton);
        *trajectories = kinematics.computeAll(self.motion());
    }
    static_assert(sizeof(glm::dvec3) == 3 * sizeof(double), "glm::dvec3 must be three packed doubles");
    const auto frames = py::ssize_t(trajectories->frameCount);
    const auto joints = py::ssize_t(trajectories->jointCount);
    double* data = trajectories->positions.empty() ? nullptr : &trajectories->positions.front().x;
    py::capsule owner(trajectories.release(), [](void* p) { delete static_cast<JointTrajectories*>(p); });
    const auto d = py::ssize_t(sizeof(double));
    return py::array_t<double>({frames, joints, py::ssize_t(3)}, {joints * 3 * d, 3 * d, d}, data, owner);
}

std::string formatName(ClipFormat format) { return format == ClipFormat::Bvh ? "bvh" : "amc"; }

// ---------------------------------------------------------------------------------------
// Parameters shared by segment(), features() and graph().

std::string methodNames()
{
    std::vector<std::string> names;
    for (Method m : {Method::Spectral, Method::Exact, Method::Pca, Method::Ppca, Method::Gmm})
        names.emplace_back(methodName(m));
    return joined(names);
}

std::string featureSetNames()
{
    std::vector<std::string> names;
    for (FeatureSet f : {FeatureSet::RootDistances, FeatureSet::JointAngles, FeatureSet::Quaternions, FeatureSet::Windowed})
        names.emplace_back(featureSetName(f));
    return joined(names);
}

FeatureSet parseFeatureSet(const std::string& name)
{
    const auto set = featureSetFromName(name);
    if (!set)
        throw std::invalid_argument("unknown features '" + name + "'; expected one of " + featureSetNames());
    return *set;
}

void requirePositive(double value, const char* name)
{
    if (!(value > 0.0) || !std::isfinite(value))
        throw std::invalid_argument(std::string(name) + " must be a positive number, got " + std::to_string(value));
}

/// The features and rate (and sigma, when `sigma` is true) as SegmentationParams.
SegmentationParams baseParams(const std::string& features, double workingFps, double windowSeconds)
{
    requirePositive(workingFps, "working_fps");
    requirePositive(windowSeconds, "window_seconds");
    SegmentationParams params;
    params.featureSet = parseFeatureSet(features);
    params.workingFps = workingFps;
    params.featureWindowSeconds = windowSeconds;
    return params;
}

/// sigma_seconds or sigma_frames (not both) in working frames; default 5 s.
double sigmaFramesFrom(std::optional<double> sigmaSeconds, std::optional<double> sigmaFrames, double workingFps)
{
    if (sigmaSeconds && sigmaFrames)
        throw std::invalid_argument("give sigma_seconds or sigma_frames, not both");
    if (sigmaFrames) {
        requirePositive(*sigmaFrames, "sigma_frames");
        return *sigmaFrames;
    }
    const double seconds = sigmaSeconds.value_or(SegmentationParams{}.sigmaSeconds());
    requirePositive(seconds, "sigma_seconds");
    return seconds * workingFps;
}

// ---------------------------------------------------------------------------------------
// segment()

struct PySegmentation {
    SegmentationResult result;
    std::vector<CutSegment> segments;
    std::string clipPath;
    double sourceFps = 0.0;
};

PySegmentation segment(PyClip& clip, std::optional<double> sigmaSeconds, std::optional<double> sigmaFrames, int k,
                       const std::string& method, bool autoK, bool autoSigma, const std::string& features,
                       double workingFps, bool refine, double minSegmentSeconds, double windowSeconds,
                       std::optional<std::size_t> memoryBudgetBytes, py::object progress)
{
    SegmentationParams params = baseParams(features, workingFps, windowSeconds);
    if (autoSigma && (sigmaSeconds || sigmaFrames))
        throw std::invalid_argument("auto_sigma=True chooses sigma: do not also give sigma_seconds or sigma_frames");
    params.sigmaFrames = sigmaFramesFrom(sigmaSeconds, sigmaFrames, workingFps);
    const auto m = methodFromName(method);
    if (!m)
        throw std::invalid_argument("unknown method '" + method + "'; expected one of " + methodNames());
    params.method = *m;
    params.k = k;
    params.autoK = autoK;
    params.autoSigma = autoSigma;
    params.refineCuts = refine;
    params.minSegmentSeconds = minSegmentSeconds;
    if (memoryBudgetBytes)
        params.memoryBudgetBytes = *memoryBudgetBytes;

    PySegmentation out;
    ProgressBridge bridge(std::move(progress));
    {
        py::gil_scoped_release release;
        out.result = clip.engine->run(params, bridge.callback());
    }
    bridge.raiseIfStopped();
    if (out.result.status == SegmentationStatus::Cancelled)
        throw OperationCancelled{};
    const Motion& motion = clip.motion();
    out.segments = toCutSegments(out.result, motion.firstFrame, motion.frameNumber(std::max(0, motion.frameCount() - 1)));
    out.clipPath = clip.clip->motionPath;
    out.sourceFps = motion.fps;
    return out;
}

py::list segmentTuples(const PySegmentation& s)
{
    py::list list;
    for (const CutSegment& segment : s.segments)
        list.append(py::make_tuple(segment.firstFrame, segment.lastFrame, text(segment.label)));
    return list;
}

py::dict segmentationDict(const PySegmentation& s)
{
    const SegmentationResult& r = s.result;
    py::list warnings;
    for (const std::string& warning : r.warnings)
        warnings.append(text(warning));
    return py::dict("cuts"_a = r.cuts, "labels"_a = r.labels, "ncut"_a = r.ncutValue, "k"_a = r.params.k,
                    "sigma_frames"_a = r.params.sigmaFrames, "sigma_seconds"_a = r.params.sigmaSeconds(),
                    "working_fps"_a = r.params.workingFps, "method"_a = std::string(methodName(r.params.method)),
                    "features"_a = std::string(featureSetName(r.params.featureSet)),
                    "status"_a = std::string(statusName(r.status)), "warnings"_a = warnings,
                    "segments"_a = segmentTuples(s), "seconds"_a = r.seconds);
}

void saveSegmentation(const PySegmentation& s, const py::object& path, bool overwrite)
{
    const std::string bytes = fsPath(path);
    const std::string extension = std::filesystem::path(bytes).extension().string();
    if (extension != ".csv" && extension != ".json")
        throw std::invalid_argument("the cut list must be a .csv or .json file, got '" + bytes + "'");
    WriteOptions options;
    options.overwrite = overwrite;
    py::gil_scoped_release release;
    if (extension == ".csv")
        writeCutsCsv(bytes, s.segments, options);
    else
        writeCutsJson(bytes, s.segments, describeResult(s.result, s.clipPath, s.sourceFps), options);
}

// ---------------------------------------------------------------------------------------
// features() and graph()

py::tuple features(PyClip& clip, const std::string& featureSet, double workingFps, double windowSeconds, bool reduced)
{
    const SegmentationParams params = baseParams(featureSet, workingFps, windowSeconds);
    std::shared_ptr<const FeatureMatrix> matrix;
    {
        py::gil_scoped_release release;
        if (reduced) {
            matrix = clip.engine->features(params);
        } else {
            FeatureOptions options;
            options.workingFps = workingFps;
            options.windowSeconds = windowSeconds;
            matrix = std::make_shared<const FeatureMatrix>(FeatureExtractor::extract(*clip.clip, params.featureSet, options));
        }
    }
    const Eigen::Index rows = matrix->values.rows(), cols = matrix->values.cols();
    py::array_t<double> values({py::ssize_t(rows), py::ssize_t(cols)});
    auto view = values.mutable_unchecked<2>();
    for (Eigen::Index i = 0; i < rows; ++i)
        for (Eigen::Index j = 0; j < cols; ++j)
            view(i, j) = matrix->values(i, j);
    py::list names;
    for (const std::string& name : matrix->names)
        names.append(text(name));
    return py::make_tuple(values, names);
}

std::shared_ptr<const BandedMatrix> graphFor(PyClip& clip, std::optional<double> sigmaSeconds, std::optional<double> sigmaFrames,
                                             const std::string& featureSet, double workingFps, double windowSeconds)
{
    SegmentationParams params = baseParams(featureSet, workingFps, windowSeconds);
    params.sigmaFrames = sigmaFramesFrom(sigmaSeconds, sigmaFrames, workingFps);
    if (clip.motion().frameCount() == 0)
        throw std::invalid_argument("the clip has no frames: no graph");
    py::gil_scoped_release release;
    return clip.engine->graph(params);
}

/// The upper band as the core stores it: (N, bandwidth + 1) float32, element (i, o) = W[i, i + o],
/// zero past the last column (the layout of `motioncuts-cli segment --export-graph`).
py::array_t<float> upperBand(const BandedMatrix& W)
{
    const py::ssize_t n = W.size(), stride = W.stride();
    py::array_t<float> upper({n, stride});
    float* out = upper.mutable_data();
    py::gil_scoped_release release;
    if (n > 0)
        std::copy(W.upperRow(0), W.upperRow(0) + std::size_t(n) * std::size_t(stride), out);
    return upper;
}

/// W as a symmetric scipy.sparse.csr_matrix (float32) holding its nonzero entries.
template <typename Index>
py::object csr(const BandedMatrix& W, std::size_t nonzeros)
{
    const int n = W.size(), band = W.bandwidth();
    py::array_t<float> data{py::ssize_t(nonzeros)};
    py::array_t<Index> indices{py::ssize_t(nonzeros)};
    py::array_t<Index> indptr{py::ssize_t(n) + 1};
    {
        float* d = data.mutable_data();
        Index* c = indices.mutable_data();
        Index* p = indptr.mutable_data();
        py::gil_scoped_release release;
        std::size_t at = 0;
        p[0] = 0;
        for (int i = 0; i < n; ++i) {
            for (int j = std::max(0, i - band); j < i; ++j) // lower triangle: W[j, i]
                if (const float v = W.upperRow(j)[i - j]; v != 0.0f) {
                    d[at] = v;
                    c[at++] = Index(j);
                }
            const float* row = W.upperRow(i);
            for (int o = 0, last = std::min(band, n - 1 - i); o <= last; ++o)
                if (row[o] != 0.0f) {
                    d[at] = row[o];
                    c[at++] = Index(i + o);
                }
            p[i + 1] = Index(at);
        }
    }
    const py::object sparse = py::module_::import("scipy.sparse");
    return sparse.attr("csr_matrix")(py::make_tuple(data, indices, indptr), "shape"_a = py::make_tuple(n, n));
}

py::object graph(PyClip& clip, std::optional<double> sigmaSeconds, std::optional<double> sigmaFrames,
                 const std::string& featureSet, double workingFps, double windowSeconds, const std::string& format)
{
    if (format != "csr" && format != "bands")
        throw std::invalid_argument("format must be 'csr' or 'bands', got '" + format + "'");
    if (format == "csr") {
        try {
            py::module_::import("scipy.sparse");
        } catch (py::error_already_set& e) {
            if (!e.matches(PyExc_ImportError))
                throw;
            throw py::import_error("motioncuts.graph() returns a scipy.sparse matrix and needs scipy (Debian: "
                                   "python3-scipy); format='bands' returns the raw band without it");
        }
    }
    const auto W = graphFor(clip, sigmaSeconds, sigmaFrames, featureSet, workingFps, windowSeconds);
    if (format == "bands")
        return upperBand(*W);
    std::size_t nonzeros = 0;
    {
        py::gil_scoped_release release;
        for (int i = 0; i < W->size(); ++i) {
            const float* row = W->upperRow(i);
            for (int o = 0, last = std::min(W->bandwidth(), W->size() - 1 - i); o <= last; ++o)
                if (row[o] != 0.0f)
                    nonzeros += o == 0 ? 1 : 2;
        }
    }
    if (nonzeros < std::size_t(std::numeric_limits<std::int32_t>::max()))
        return csr<std::int32_t>(*W, nonzeros);
    return csr<std::int64_t>(*W, nonzeros);
}

// ---------------------------------------------------------------------------------------
// evaluate()

struct PyEvaluation {
    CutEvaluation evaluation;
};

PyEvaluation evaluate(const std::vector<int>& cuts, const py::object& truth, double tolerance, double fps,
                      bool transitionWindows, const std::string& trial)
{
    GroundTruth groundTruth;
    if (py::isinstance<py::str>(truth) || py::isinstance<py::bytes>(truth) || py::hasattr(truth, "__fspath__")) {
        const std::string bytes = fsPath(truth);
        requireFile(truth, bytes);
        py::gil_scoped_release release;
        groundTruth = GroundTruthReader::read(bytes, trial);
    } else {
        for (int frame : truth.cast<std::vector<int>>())
            groundTruth.cuts.push_back({frame, frame, frame});
        groundTruth.fps = fps;
    }
    EvaluationOptions options;
    options.toleranceSeconds = tolerance;
    options.fps = fps;
    options.useTransitionWindows = transitionWindows;
    PyEvaluation out;
    out.evaluation = evaluateCuts(cuts, groundTruth, options);
    return out;
}

py::dict evaluationDict(const PyEvaluation& e)
{
    const CutEvaluation& v = e.evaluation;
    return py::dict("precision"_a = v.precision, "recall"_a = v.recall, "f1"_a = v.f1, "correct"_a = v.correct,
                    "reported"_a = v.reported, "truth"_a = v.truth,
                    "mean_boundary_error_seconds"_a = v.meanBoundaryErrorSeconds, "matched_truth"_a = v.matchedTruth);
}

} // namespace

} // namespace motioncuts::python

PYBIND11_MODULE(motioncuts, m)
{
    using namespace motioncuts;
    using namespace motioncuts::python;

    m.doc() = "MotionCuts: normalized-cut segmentation of motion-capture clips (Yun, Park and Jung).\n\n"
              "    clip = motioncuts.load('86_01.amc')\n"
              "    result = motioncuts.segment(clip, sigma_seconds=5.0, k=7)\n"
              "    result.cuts  # source frame numbers where each new segment starts\n";
    m.attr("__version__") = MOTIONCUTS_VERSION;

    // ParseError(ValueError): str() is "path:line:column: message"; .path, .line, .column,
    // .message hold the parts (line/column 0 when not tied to one).
    py::dict scope = m.attr("__dict__");
    py::exec(R"(
class ParseError(ValueError):
    """A problem in a clip or ground-truth file; str() reads "path:line:column: message".

    Attributes: path, line and column (1-based; 0 when not tied to one), message."""
    def __init__(self, text, path="", line=0, column=0, message=None):
        super().__init__(text)
        self.path = path
        self.line = line
        self.column = column
        self.message = text if message is None else message

class Cancelled(Exception):
    """A run stopped because its progress callback returned False."""
)",
             scope);
    g_parseErrorType = py::object(m.attr("ParseError")).release(); // kept for the module's lifetime
    g_cancelledType = py::object(m.attr("Cancelled")).release();
    py::register_exception_translator(&translateException);

    py::class_<PyClip, std::shared_ptr<PyClip>>(m, "Clip", "A motion clip (AMC with its ASF, or BVH); see motioncuts.load().")
        .def_property_readonly("frames", [](const PyClip& c) { return c.motion().frameCount(); }, "Number of frames")
        .def_property_readonly("fps", [](const PyClip& c) { return c.motion().fps; }, "Capture rate (frames per second)")
        .def_property_readonly("first_frame", [](const PyClip& c) { return c.motion().firstFrame; },
                               "Source frame number of the first frame (CMU AMC clips may start above 1)")
        .def_property_readonly("last_frame", [](const PyClip& c) { return c.motion().frameNumber(c.motion().frameCount() - 1); })
        .def_property_readonly("duration", [](const PyClip& c) { return c.motion().durationSeconds(); }, "Seconds")
        .def_property_readonly("format", [](const PyClip& c) { return formatName(c.clip->format); }, "'amc' or 'bvh'")
        .def_property_readonly("path", [](const PyClip& c) { return pathText(c.clip->motionPath); })
        .def_property_readonly("skeleton_path", [](const PyClip& c) -> py::object {
            if (c.clip->skeletonPath.empty())
                return py::none();
            return pathText(c.clip->skeletonPath);
        }, "The ASF of an AMC clip; None for BVH")
        .def_property_readonly("joint_names", [](const PyClip& c) {
            py::list names;
            for (const Joint& joint : c.clip->skeleton.joints)
                names.append(text(joint.name));
            return names;
        }, "One name per joint, in the order of positions()' joint axis")
        .def_property_readonly("joint_parents", [](const PyClip& c) {
            std::vector<int> parents;
            for (const Joint& joint : c.clip->skeleton.joints)
                parents.push_back(joint.parent);
            return parents;
        }, "Parent joint index of each joint (-1 for the first)")
        .def("positions", &positions,
             "Joint positions of every frame: float64 array (frames, joints, 3) in metres, Y up.\n"
             "Each joint's point is its tip (an Acclaim bone's end; a BVH joint's first segment end);\n"
             "joint 0 of an Acclaim clip is the root position.")
        .def("frame_numbers", [](const PyClip& c) {
            py::array_t<int> numbers(c.motion().frameCount());
            auto view = numbers.mutable_unchecked<1>();
            for (int row = 0; row < c.motion().frameCount(); ++row)
                view(row) = c.motion().frameNumber(row);
            return numbers;
        }, "Source frame number of every frame")
        .def("working_frames", [](const PyClip& c, double workingFps) {
            requirePositive(workingFps, "working_fps");
            const std::vector<int> rows = FeatureExtractor::sampleRows(c.motion().frameCount(), c.motion().fps, workingFps);
            py::array_t<int> numbers(py::ssize_t(rows.size()));
            auto view = numbers.mutable_unchecked<1>();
            for (std::size_t i = 0; i < rows.size(); ++i)
                view(py::ssize_t(i)) = c.motion().frameNumber(rows[i]);
            return numbers;
        }, "working_fps"_a = SegmentationParams{}.workingFps,
             "Source frame number of each working frame at working_fps: the rows of features() and graph()")
        .def("__len__", [](const PyClip& c) { return c.motion().frameCount(); })
        .def("__repr__", [](const PyClip& c) {
            const std::string name = std::filesystem::path(c.clip->motionPath).filename().string();
            return py::str("<motioncuts.Clip {!r}: {} frames at {:g} fps, {} joints>")
                .format(pathText(name), c.motion().frameCount(), c.motion().fps, c.clip->skeleton.joints.size());
        });

    m.def("load", &load, "path"_a, py::kw_only(), "asf"_a = py::none(), "fps"_a = AmcReadOptions{}.fps,
          "units"_a = py::none(), "up"_a = py::none(),
          "Load a clip: an .amc (its ASF found beside it unless asf= is given; fps= its capture rate,\n"
          "which AMC files do not store) or a .bvh. units= 'm'|'cm'|'in'|'mm' and up= 'y'|'z' override\n"
          "the file's (or, for BVH, the guessed) length unit and up axis.\n"
          "Raises FileNotFoundError for a missing file and motioncuts.ParseError for a broken one.");

    py::class_<PySegmentation>(m, "Segmentation", "The result of motioncuts.segment().")
        .def_property_readonly("cuts", [](const PySegmentation& s) { return s.result.cuts; },
                               "Source frame number of the first frame of each new segment")
        .def_property_readonly("labels", [](const PySegmentation& s) { return s.result.labels; },
                               "Cluster label of each segment (len(cuts) + 1)")
        .def_property_readonly("ncut", [](const PySegmentation& s) { return s.result.ncutValue; },
                               "Ncut value of the partition on the graph W of these parameters")
        .def_property_readonly("k", [](const PySegmentation& s) { return s.result.params.k; }, "K used (chosen, with auto_k)")
        .def_property_readonly("sigma_frames", [](const PySegmentation& s) { return s.result.params.sigmaFrames; },
                               "Sigma used, in working frames (chosen, with auto_sigma)")
        .def_property_readonly("sigma_seconds", [](const PySegmentation& s) { return s.result.params.sigmaSeconds(); })
        .def_property_readonly("working_fps", [](const PySegmentation& s) { return s.result.params.workingFps; })
        .def_property_readonly("method", [](const PySegmentation& s) { return std::string(methodName(s.result.params.method)); })
        .def_property_readonly("features", [](const PySegmentation& s) { return std::string(featureSetName(s.result.params.featureSet)); })
        .def_property_readonly("status", [](const PySegmentation& s) { return std::string(statusName(s.result.status)); })
        .def_property_readonly("warnings", [](const PySegmentation& s) {
            py::list warnings;
            for (const std::string& warning : s.result.warnings)
                warnings.append(text(warning));
            return warnings;
        })
        .def_property_readonly("segments", &segmentTuples,
                               "(start_frame, end_frame, label) per segment, inclusive source frame numbers")
        .def_property_readonly("seconds", [](const PySegmentation& s) { return s.result.seconds; }, "Wall time of the run")
        .def("to_dict", &segmentationDict)
        .def("save", &saveSegmentation, "path"_a, py::kw_only(), "overwrite"_a = false,
             "Write the cut list as the CLI and the editor do: FILE.csv (start_frame,end_frame,label) or FILE.json")
        .def("__repr__", [](const PySegmentation& s) {
            return py::str("<motioncuts.Segmentation K={} cuts={} ncut={:.4f} ({}, sigma {:g} s)>")
                .format(s.result.segmentCount(), s.result.cuts, s.result.ncutValue, methodName(s.result.params.method),
                        s.result.params.sigmaSeconds());
        });

    const SegmentationParams defaults;
    static const std::string segmentDoc =
        "Segment a clip into behaviours; returns a Segmentation (cuts, labels, ncut, k, sigma_frames, ...).\n\n"
        "sigma_seconds (default 5, as the editor shows it) or sigma_frames (at working_fps), not both;\n"
        "method: " + methodNames() + "; features: " + featureSetNames() + ".\n"
        "auto_k / auto_sigma choose K / sigma from the data. refine re-places the windowed graph's cuts\n"
        "on the features over half the window. progress(fraction) is called now and then; returning False stops the\n"
        "run (motioncuts.Cancelled). The GIL is released while it runs; Ctrl-C interrupts it.";
    m.def("segment", &segment, "clip"_a, py::kw_only(), "sigma_seconds"_a = py::none(), "sigma_frames"_a = py::none(),
          "k"_a = defaults.k, "method"_a = std::string(methodName(defaults.method)), "auto_k"_a = defaults.autoK,
          "auto_sigma"_a = defaults.autoSigma, "features"_a = std::string(featureSetName(defaults.featureSet)),
          "working_fps"_a = defaults.workingFps, "refine"_a = defaults.refineCuts,
          "min_segment_seconds"_a = defaults.minSegmentSeconds, "window_seconds"_a = defaults.featureWindowSeconds,
          "memory_budget_bytes"_a = py::none(), "progress"_a = py::none(),
          segmentDoc.c_str());

    m.def("features", &features, "clip"_a, py::kw_only(), "features"_a = std::string(featureSetName(defaults.featureSet)),
          "working_fps"_a = defaults.workingFps, "window_seconds"_a = defaults.featureWindowSeconds, "reduced"_a = true,
          "Per-working-frame features: (values, names) with values a float64 array (rows, columns).\n"
          "reduced=True (default): exactly the matrix segment() and graph() build W from (the windowed and\n"
          "joint-angle sets projected onto their leading principal axes, columns 'pc1'...).\n"
          "reduced=False: every standardised feature column, named. Rows: clip.working_frames(working_fps).");

    m.def("graph", &graph, "clip"_a, py::kw_only(), "sigma_seconds"_a = py::none(), "sigma_frames"_a = py::none(),
          "features"_a = std::string(featureSetName(defaults.featureSet)), "working_fps"_a = defaults.workingFps,
          "window_seconds"_a = defaults.featureWindowSeconds, "format"_a = "csr",
          "The motion similarity graph W that segment() with these parameters cuts (before refinement).\n"
          "format='csr': a symmetric scipy.sparse.csr_matrix (float32, N x N, N working frames, its\n"
          "nonzero entries). format='bands': the upper band as stored, a float32 array (N, bandwidth + 1)\n"
          "with element (i, o) = W[i, i + o] (zero past the last column), as `motioncuts-cli segment\n"
          "--export-graph` writes it.");

    py::class_<PyEvaluation>(m, "Evaluation", "Cuts scored against ground truth (motioncuts.evaluate()).")
        .def_property_readonly("precision", [](const PyEvaluation& e) { return e.evaluation.precision; }, "Percent")
        .def_property_readonly("recall", [](const PyEvaluation& e) { return e.evaluation.recall; }, "Percent")
        .def_property_readonly("f1", [](const PyEvaluation& e) { return e.evaluation.f1; }, "Percent")
        .def_property_readonly("correct", [](const PyEvaluation& e) { return e.evaluation.correct; })
        .def_property_readonly("reported", [](const PyEvaluation& e) { return e.evaluation.reported; })
        .def_property_readonly("truth", [](const PyEvaluation& e) { return e.evaluation.truth; })
        .def_property_readonly("mean_boundary_error_seconds",
                               [](const PyEvaluation& e) { return e.evaluation.meanBoundaryErrorSeconds; })
        .def_property_readonly("matched_truth", [](const PyEvaluation& e) { return e.evaluation.matchedTruth; },
                               "Per reported cut: index of the true cut it matched, or -1")
        .def("to_dict", &evaluationDict)
        .def("__repr__", [](const PyEvaluation& e) {
            return py::str("<motioncuts.Evaluation precision={:.1f} recall={:.1f} f1={:.1f} ({} of {} cuts)>")
                .format(e.evaluation.precision, e.evaluation.recall, e.evaluation.f1, e.evaluation.correct, e.evaluation.truth);
        });

    m.def("evaluate", &evaluate, "cuts"_a, "truth"_a, py::kw_only(), "tolerance"_a = EvaluationOptions{}.toleranceSeconds,
          "fps"_a = EvaluationOptions{}.fps, "transition_windows"_a = EvaluationOptions{}.useTransitionWindows,
          "trial"_a = "",
          "Score cuts (source frame numbers at fps) against the truth: a list of true cut frames, or the\n"
          "path of a ground-truth file (an ACA table, with trial='86_01' when it holds several, or a\n"
          "start_frame,end_frame,label CSV). A cut within tolerance seconds of a true cut (or inside its\n"
          "transition window) is correct; matching is one-to-one. Precision, recall and F1 in percent.");
}
