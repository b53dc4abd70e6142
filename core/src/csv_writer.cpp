#include "formation/csv_writer.h"

#include <charconv>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace formation {

namespace {

/// The columns of a few consecutive frames, copied from the simulation so that
/// it can go on while they are formatted.
struct Chunk {
    int n = 0;
    bool header = false;  ///< the header line goes first
    bool last = false;  ///< ends with t = N: write everything out
    std::vector<int> t;  ///< t of each frame
    std::vector<char> hasInputs;  ///< per frame: false for t = N
    std::vector<double> x, y, theta, u1, u2;  ///< n values per frame (inputs 0 where absent)
    std::vector<std::int8_t> u3;

    std::size_t rows() const { return x.size(); }
    void clear() {
        header = last = false;
        t.clear();
        hasInputs.clear();
        x.clear();
        y.clear();
        theta.clear();
        u1.clear();
        u2.clear();
        u3.clear();
    }
};

/// One formatted number and the bits of the double it came from.
struct Text {
    std::uint64_t bits = 0;
    std::uint32_t len = 0;  ///< 0: empty
    char text[28];
};

constexpr std::size_t kBuffer = 1u << 20;  // bytes per write() to the stream
constexpr std::size_t kMaxRow = 256;  // a row is at most ~150 bytes
constexpr std::size_t kChunkRows = 1u << 14;
constexpr std::size_t kQueued = 3;  // chunks waiting for the formatter

inline std::uint64_t bitsOf(double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
}

/// Formats rows into a buffer and writes it out. The shortest round-trip text
/// of a double depends only on its bits, so values that repeat (the heading
/// of a robot that does not turn, the few values of u_i1 and u_i2 of (8)) are
/// formatted once and copied.
class Formatter {
public:
    explicit Formatter(std::ostream& out) : out_(out), buffer_(kBuffer + kMaxRow) {}

    void write(const Chunk& c) {
        if (c.header) put("t,robot,x,y,theta,u1,u2,u3\n");
        if (c.n != n_) setRobots(c.n);
        std::size_t k = 0;
        for (std::size_t f = 0; f < c.t.size(); ++f) {
            char prefix[16];
            char* pe = std::to_chars(prefix, prefix + 14, c.t[f]).ptr;
            *pe++ = ',';
            const std::size_t plen = static_cast<std::size_t>(pe - prefix);
            const bool in = c.hasInputs[f] != 0;
            for (int i = 0; i < n_; ++i, ++k) {
                if (p_ >= end_) flush();
                char* p = p_;
                std::memcpy(p, prefix, plen);
                p += plen;
                std::memcpy(p, &labels_[static_cast<std::size_t>(i) * kLabel], kLabel);  // "i+1," + padding
                p += labelLen_[static_cast<std::size_t>(i)];
                p = std::to_chars(p, p + 32, c.x[k]).ptr;
                *p++ = ',';
                p = std::to_chars(p, p + 32, c.y[k]).ptr;
                *p++ = ',';
                p = copy(p, theta_[static_cast<std::size_t>(i)], c.theta[k]);
                *p++ = ',';
                if (in) {
                    p = copy(p, small_[slotOf(c.u1[k])], c.u1[k]);
                    *p++ = ',';
                    p = copy(p, small_[slotOf(c.u2[k])], c.u2[k]);
                    *p++ = ',';
                    p = std::to_chars(p, p + 8, static_cast<int>(c.u3[k])).ptr;
                } else {
                    *p++ = ',';
                    *p++ = ',';
                }
                *p++ = '\n';
                p_ = p;
            }
        }
    }

    void flush() {
        const char* b = buffer_.data();
        if (p_ > b) out_.write(b, static_cast<std::streamsize>(p_ - b));
        p_ = buffer_.data();
    }

private:
    static constexpr std::size_t kLabel = 12;  // "1000000," fits

    void put(const char* s) {
        const std::size_t len = std::strlen(s);
        std::memcpy(p_, s, len);
        p_ += len;
    }
    void setRobots(int n) {
        n_ = n;
        labels_.assign(static_cast<std::size_t>(n) * kLabel, '\0');
        labelLen_.assign(static_cast<std::size_t>(n), 0);
        theta_.assign(static_cast<std::size_t>(n), Text{});
        for (int i = 0; i < n; ++i) {
            char* l = &labels_[static_cast<std::size_t>(i) * kLabel];
            char* e = std::to_chars(l, l + kLabel - 1, i + 1).ptr;
            *e++ = ',';
            labelLen_[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(e - l);
        }
    }
    static std::size_t slotOf(double v) { return static_cast<std::size_t>((bitsOf(v) * 0x9E3779B97F4A7C15ull) >> 56); }
    /// The text of v, from the cache entry when it holds v's bits.
    static char* copy(char* p, Text& c, double v) {
        const std::uint64_t b = bitsOf(v);
        if (c.len == 0 || c.bits != b) {
            c.bits = b;
            c.len = static_cast<std::uint32_t>(std::to_chars(c.text, c.text + sizeof c.text, v).ptr - c.text);
        }
        std::memcpy(p, c.text, sizeof c.text);  // fixed size: one move; only len bytes count
        return p + c.len;
    }

    std::ostream& out_;
    std::vector<char> buffer_;
    char* p_ = buffer_.data();
    char* end_ = buffer_.data() + kBuffer;
    int n_ = -1;
    std::vector<char> labels_;
    std::vector<std::uint8_t> labelLen_;
    std::vector<Text> theta_;  ///< per robot: its last heading
    Text small_[256];  ///< u_i1, u_i2 by a hash of the bits
};

}  // namespace

struct CsvWriter::Impl {
    explicit Impl(std::ostream& o) : out(o), formatter(o) {}

    std::ostream& out;
    Formatter formatter;  // used by the worker only
    std::mutex m;
    std::condition_variable cv;
    std::deque<std::unique_ptr<Chunk>> queued, spare;
    std::unique_ptr<Chunk> filling;
    bool busy = false;  // the worker holds a chunk
    bool stop = false;
    std::exception_ptr error;
    std::thread worker;

    void work() {
        std::unique_lock<std::mutex> lock(m);
        for (;;) {
            cv.wait(lock, [&] { return stop || !queued.empty(); });
            if (stop) return;
            std::unique_ptr<Chunk> c = std::move(queued.front());
            queued.pop_front();
            busy = true;
            lock.unlock();
            try {
                if (!error) formatter.write(*c);
                if (c->last) formatter.flush();
            } catch (...) {
                lock.lock();
                error = std::current_exception();
                lock.unlock();
            }
            c->clear();
            lock.lock();
            spare.push_back(std::move(c));
            busy = false;
            cv.notify_all();
        }
    }

    void rethrow() {
        if (error) std::rethrow_exception(error);
    }

    /// Hands the filling chunk to the worker (waits while kQueued are waiting).
    void submit() {
        std::unique_lock<std::mutex> lock(m);
        cv.wait(lock, [&] { return queued.size() < kQueued || error; });
        rethrow();
        queued.push_back(std::move(filling));
        cv.notify_all();
    }

    /// Waits until everything submitted is written.
    void drain() {
        std::unique_lock<std::mutex> lock(m);
        cv.wait(lock, [&] { return (queued.empty() && !busy) || error; });
        rethrow();
    }

    Chunk& chunk() {
        if (!filling) {
            std::lock_guard<std::mutex> lock(m);
            if (!spare.empty()) {
                filling = std::move(spare.front());
                spare.pop_front();
            } else {
                filling = std::make_unique<Chunk>();
            }
        }
        return *filling;
    }
};

CsvWriter::CsvWriter(std::ostream& out, bool twin) : twin_(twin), impl_(std::make_unique<Impl>(out)) {}

CsvWriter::~CsvWriter() {
    if (impl_->worker.joinable()) {
        {
            std::lock_guard<std::mutex> lock(impl_->m);
            impl_->stop = true;
        }
        impl_->cv.notify_all();
        impl_->worker.join();
    }
}

void CsvWriter::onFrame(const Frame& f) {
    Impl& im = *impl_;
    if (!im.worker.joinable()) im.worker = std::thread([&im] { im.work(); });
    const LoopState& s = twin_ ? *f.twin : *f.state;
    const StepInputs* in = twin_ ? f.twinInputs : f.inputs;
    const int n = s.size();
    // A new run on the same writer (or another team size) starts a new chunk.
    if (im.filling && im.filling->rows() > 0 && (f.t == 0 || im.filling->n != n)) im.submit();
    Chunk& c = im.chunk();
    if (f.t == 0) c.header = true;
    c.n = n;
    c.t.push_back(f.t);
    c.hasInputs.push_back(in != nullptr);
    c.x.insert(c.x.end(), s.x.begin(), s.x.end());
    c.y.insert(c.y.end(), s.y.begin(), s.y.end());
    c.theta.insert(c.theta.end(), s.theta.begin(), s.theta.end());
    if (in) {
        c.u1.insert(c.u1.end(), in->u1.begin(), in->u1.end());
        c.u2.insert(c.u2.end(), in->u2.begin(), in->u2.end());
        c.u3.insert(c.u3.end(), in->u3.begin(), in->u3.end());
    } else {
        c.u1.resize(c.x.size(), 0.0);
        c.u2.resize(c.x.size(), 0.0);
        c.u3.resize(c.x.size(), 0);
    }
    const bool last = f.t == f.steps;
    c.last = last;
    if (last || c.rows() >= kChunkRows) im.submit();
    if (last) {
        im.drain();
        im.out.flush();
    }
}

}  // namespace formation
