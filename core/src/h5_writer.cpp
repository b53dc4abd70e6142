#include "formation/h5_writer.h"

#include "formation/atomic_file.h"

#include <hdf5.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <vector>

namespace formation {

namespace {

/// One (rows x n) array of the file, with the rows not yet written.
struct Column {
    hid_t dataset = -1;
    hid_t memType = -1;  // H5T_NATIVE_DOUBLE or H5T_NATIVE_INT8 (not owned)
    std::size_t size = 8;  // bytes per value
    std::vector<char> rows;  // buffered rows, row-major
    hsize_t written = 0;  // rows already in the file
    hsize_t buffered = 0;
};

constexpr std::size_t kBufferBytes = 1u << 20;
/// Datasets larger than this are chunked (one chunk per buffered write) and
/// compressed (shuffle + deflate level 1); smaller ones stay contiguous.
constexpr hsize_t kChunkedAbove = 1u << 20;

/// What each dataset holds (attributes "units" and "description"), docs/cli.md.
struct ColumnInfo {
    const char* name;
    const char* units;
    const char* description;
};
constexpr ColumnInfo kColumns[6] = {
    {"x", "m", "x_i1(t): position of robot i (column i - 1) at step t (row t), model (1)"},
    {"y", "m", "x_i2(t): position of robot i (column i - 1) at step t (row t), model (1)"},
    {"theta", "rad", "theta_i(t): heading of robot i at step t, wrapped into (-pi, pi]"},
    {"u1", "m", "u_i1(t) of (8): the step length (negative: backwards or to the left), applied from t to t + 1"},
    {"u2", "rad", "u_i2(t) of (8): the turn before the step, 0 or pi/m (rotation step)"},
    {"u3", "1", "u_i3(t) of (8): 0 walks along the heading, 1 to the right of it"},
};

}  // namespace

struct H5Writer::Impl {
    std::string path;
    std::unique_ptr<AtomicFile> out;  // the file HDF5 writes, the target once committed
    hid_t file = -1;
    bool committed = false;
    int n = 0;
    hsize_t perFlush = 1;  // rows per write
    // x, y, theta, u1, u2, u3; then the twin's.
    std::vector<Column> columns;

    [[noreturn]] void fail(const std::string& what) const { throw OutputError(path + ": " + what); }
    void check(herr_t r, const char* what) const {
        if (r < 0) fail(std::string(what) + " failed (disk full?)");
    }
    void checkId(hid_t id, const char* what) const {
        if (id < 0) fail(std::string(what) + " failed");
    }

    void stringAttribute(const char* name, const std::string& text) { stringAttribute(file, name, text); }
    void stringAttribute(hid_t object, const char* name, const std::string& text) {
        const hid_t type = H5Tcopy(H5T_C_S1);
        checkId(type, "HDF5 string type");
        H5Tset_size(type, H5T_VARIABLE);
        H5Tset_cset(type, H5T_CSET_UTF8);
        const hid_t space = H5Screate(H5S_SCALAR);
        const hid_t attr = H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
        const char* data = text.c_str();
        const herr_t w = attr < 0 ? -1 : H5Awrite(attr, type, &data);
        if (attr >= 0) H5Aclose(attr);
        H5Sclose(space);
        H5Tclose(type);
        check(w, "writing an attribute");
    }

    /// Chunked and compressed above kChunkedAbove bytes; chunks of `chunkRows` rows.
    hid_t createProperties(hsize_t rows, hsize_t rowBytes, hsize_t chunkRows) const {
        const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
        checkId(dcpl, "HDF5 dataset properties");
        if (rows * rowBytes > kChunkedAbove && H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) {
            const hsize_t chunk[2] = {std::clamp<hsize_t>(chunkRows, 1, rows), static_cast<hsize_t>(n)};
            if (H5Pset_chunk(dcpl, 2, chunk) < 0 || H5Pset_shuffle(dcpl) < 0 || H5Pset_deflate(dcpl, 1) < 0) {
                H5Pclose(dcpl);
                fail("setting up compression failed");
            }
        }
        return dcpl;
    }

    void describe(hid_t object, const ColumnInfo& info) {
        stringAttribute(object, "units", info.units);
        stringAttribute(object, "description", info.description);
    }

    void addColumn(hid_t where, const ColumnInfo& info, hsize_t rows, bool int8, bool twin) {
        const hsize_t dims[2] = {rows, static_cast<hsize_t>(n)};
        const hid_t space = H5Screate_simple(2, dims, nullptr);
        checkId(space, "HDF5 dataspace");
        const hid_t fileType = int8 ? H5T_STD_I8LE : H5T_IEEE_F64LE;
        const hid_t dcpl = createProperties(rows, static_cast<hsize_t>(n) * (int8 ? 1 : 8), perFlush);
        const hid_t d = H5Dcreate2(where, info.name, fileType, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
        H5Pclose(dcpl);
        H5Sclose(space);
        checkId(d, "creating a dataset");
        Column c;
        c.dataset = d;
        c.memType = int8 ? H5T_NATIVE_INT8 : H5T_NATIVE_DOUBLE;
        c.size = int8 ? 1 : 8;
        c.rows.resize(static_cast<std::size_t>(perFlush) * static_cast<std::size_t>(n) * c.size);
        columns.push_back(std::move(c));  // closed by close() from here on
        stringAttribute(d, "units", info.units);
        stringAttribute(d, "description",
                        twin ? std::string("unquantized twin x*(t) (u1 = ||v_i||_2, u2 = u3 = 0, heading held): ") +
                                   info.description
                             : std::string(info.description));
    }

    void flush(Column& c) {
        if (c.buffered == 0) return;
        const hsize_t start[2] = {c.written, 0}, count[2] = {c.buffered, static_cast<hsize_t>(n)};
        const hid_t fileSpace = H5Dget_space(c.dataset);
        const hid_t memSpace = H5Screate_simple(2, count, nullptr);
        herr_t r = fileSpace < 0 || memSpace < 0
                       ? -1
                       : H5Sselect_hyperslab(fileSpace, H5S_SELECT_SET, start, nullptr, count, nullptr);
        if (r >= 0) r = H5Dwrite(c.dataset, c.memType, memSpace, fileSpace, H5P_DEFAULT, c.rows.data());
        if (memSpace >= 0) H5Sclose(memSpace);
        if (fileSpace >= 0) H5Sclose(fileSpace);
        check(r, "writing");
        c.written += c.buffered;
        c.buffered = 0;
    }

    template <class T>
    void append(Column& c, const std::vector<T>& values) {
        std::memcpy(c.rows.data() + static_cast<std::size_t>(c.buffered) * static_cast<std::size_t>(n) * c.size,
                    values.data(), static_cast<std::size_t>(n) * c.size);
        if (++c.buffered == perFlush) flush(c);
    }

    /// The dataset t = 0..steps (int64): the step of each row of x, y, theta (and of u for t < steps).
    void writeTime(int steps) {
        const hsize_t dims[1] = {static_cast<hsize_t>(steps) + 1};
        std::vector<long long> t(dims[0]);
        for (hsize_t k = 0; k < dims[0]; ++k) t[k] = static_cast<long long>(k);
        const hid_t space = H5Screate_simple(1, dims, nullptr);
        checkId(space, "HDF5 dataspace");
        const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
        if (dims[0] * 8 > kChunkedAbove && H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) {
            const hsize_t chunk[1] = {kBufferBytes / 8};
            H5Pset_chunk(dcpl, 1, chunk);
            H5Pset_shuffle(dcpl);
            H5Pset_deflate(dcpl, 1);
        }
        const hid_t d = H5Dcreate2(file, "t", H5T_STD_I64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
        H5Pclose(dcpl);
        H5Sclose(space);
        checkId(d, "creating the dataset t");
        const herr_t w = H5Dwrite(d, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, t.data());
        describe(d, {"t", "step", "t: the discrete time of each row of x, y, theta (of u1, u2, u3 for t < N)"});
        const herr_t r = H5Dclose(d);
        check(w < 0 ? w : r, "writing the dataset t");
    }

    void close() {
        for (Column& c : columns)
            if (c.dataset >= 0) H5Dclose(c.dataset);
        columns.clear();
        if (file >= 0) H5Fclose(file);
        file = -1;
    }
};

H5Writer::H5Writer(std::string path, const std::string& scenarioJson) : impl_(std::make_unique<Impl>()) {
    Impl& im = *impl_;
    im.path = std::move(path);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by the return values
    // HDF5 opens the file by name and resolves it (H5F__build_actual_name), which an unnamed file's
    // /proc/self/fd/N does not survive: a named temporary file, removed on failure and by the CLI's
    // SIGINT/SIGTERM handler (removeUncommittedFiles), though not after SIGKILL.
    im.out = std::make_unique<AtomicFile>(im.path, AtomicFile::Kind::Named);
    if (!im.out->ok()) im.fail("cannot create the HDF5 file: " + im.out->error());
    im.file = H5Fcreate(im.out->writePath().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (im.file < 0) {
        im.out->discard();
        im.fail("cannot create the HDF5 file");
    }
    im.stringAttribute("scenario", scenarioJson);
}

H5Writer::~H5Writer() {
    Impl& im = *impl_;
    im.close();
    if (!im.committed && im.out) im.out->discard();
}

void H5Writer::onFrame(const Frame& f) {
    Impl& im = *impl_;
    if (f.t == 0) {
        if (!im.columns.empty()) im.fail("one HDF5 file per run");
        im.n = f.state->size();
        im.writeTime(f.steps);
        const std::size_t rowBytes = static_cast<std::size_t>(std::max(im.n, 1)) * 8;
        im.perFlush = std::clamp<hsize_t>(kBufferBytes / rowBytes, 1, static_cast<hsize_t>(f.steps) + 1);
        const hsize_t states = static_cast<hsize_t>(f.steps) + 1, inputs = static_cast<hsize_t>(f.steps);
        hid_t where = im.file;
        for (int k = 0; k < (f.twin ? 2 : 1); ++k) {
            if (k == 1) {
                where = H5Gcreate2(im.file, "twin", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
                im.checkId(where, "creating the group twin");
            }
            for (int col = 0; col < 6; ++col)
                im.addColumn(where, kColumns[col], col < 3 ? states : inputs, col == 5, k == 1);
            if (k == 1) H5Gclose(where);
        }
    }
    const LoopState* states[2] = {f.state, f.twin};
    const StepInputs* inputs[2] = {f.inputs, f.twinInputs};
    for (std::size_t k = 0; k * 6 < im.columns.size(); ++k) {
        Column* c = &im.columns[6 * k];
        im.append(c[0], states[k]->x);
        im.append(c[1], states[k]->y);
        im.append(c[2], states[k]->theta);
        if (inputs[k]) {
            im.append(c[3], inputs[k]->u1);
            im.append(c[4], inputs[k]->u2);
            im.append(c[5], inputs[k]->u3);
        }
    }
    if (f.t == f.steps)
        for (Column& c : im.columns) im.flush(c);
}

void H5Writer::addAttribute(const std::string& name, const std::string& text) {
    impl_->stringAttribute(name.c_str(), text);
}

void H5Writer::commit(const std::string& analysisJson) {
    Impl& im = *impl_;
    im.stringAttribute("analysis", analysisJson);
    for (Column& c : im.columns) im.flush(c);
    for (Column& c : im.columns) {
        const herr_t r = H5Dclose(c.dataset);
        c.dataset = -1;
        im.check(r, "closing a dataset");
    }
    const herr_t r = H5Fclose(im.file);
    im.file = -1;
    im.check(r, "closing the file");
    const std::string failed = im.out->commit();
    if (!failed.empty()) im.fail(failed);
    im.committed = true;
}

}  // namespace formation
