// UI benchmarks of the designer at scale, with the real main window
// the app shows (canvas, simulation overlay, Checks dock, plot docks) at
// 1280 x 800 on the offscreen platform, for `formation-cli generate --robots N
// --seed 42 --degree 2` scenarios.
//
// BM_PlayFrame/N/T0: one frame of Play from t = T0 on: the time cursor
// advances one step the way the play timer does (SimModel::step),
// everything that listens runs (overlay items, plot cursors and queued
// replots, toolbar), and the window's dirty region is painted synchronously.
// Counters: ms/frame, frames/s, and paints/frame (viewport paint events per
// frame, must be 1). The frame time grows with t (longer trails): T0 = 0 is
// the start of a run, T0 = 900 its end (N = 1000); at t = N the loop goes
// back to T0 untimed.
//
// BM_DragRobot/N: one mouse move of a drag with the select tool on a robot
// (Shift: no snapping, so every move changes the design): undo command
// merge, Document::changed, scene sync, the recompute request to the worker,
// whatever results the worker delivers meanwhile, and the repaint. Counters:
// ms/move (mean), max_ms (the slowest move: a stutter), results (simulation
// results that arrived and were shown during the drag), busy (fraction of
// moves after which the worker was still computing: the move did not wait).
//
// BM_ShowResult/N: what the UI thread does when the worker delivers a result
// (e.g. when the user pauses during a drag): the overlay, plots, Checks dock
// and toolbar take the new result, then the repaint. Counter: ms/result.
//
// BM_EditToQuickChecks/N: an edit until the Checks dock shows (C1) and (C2) of the
// edited design (the quick result, sent before the run at N x n >= kQuickResultWork).
//
// BM_OpenDesign/N: File > Open of a generated N-robot file in a new window until the
// window with the robots is painted (the run goes on behind it).
//
// At N = 10 000 the design is drawn as one image while the run is shown past t = 0
// (ui/playback/designbackdrop.h); PlayFrame/10000/0's first frame captures it.
//
// BM_ExportCanvas/F: File > Export Canvas of the paper's Fig. 7 example
// (formation::paperExample()) with its result at t = 60 (trails, desired
// path): F = 0 PNG, 1 SVG, 2 PDF, written through QSaveFile into a temporary
// folder. Counter: bytes of the file.
//
// Times: wall ("Time") and the UI thread's CPU ("CPU"); the worker threads
// are not in CPU. Run: QT_QPA_PLATFORM=offscreen (set here when unset)
//   build/bench/bench_ui --benchmark_repetitions=3

#include "canvas/canvasview.h"
#include "canvas/formationscene.h"
#include "canvas/robotitem.h"
#include "document.h"
#include "filecontroller.h"
#include "formation/analysis.h"
#include "formation/generate.h"
#include "formation/scenario_io.h"
#include "mainwindow.h"
#include "sim/simmodel.h"
#include "simdocks.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QMouseEvent>
#include <QStyleFactory>
#include <QTemporaryDir>
#include <QUndoStack>
#include <qcustomplot.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>

namespace {

/// Counts paint events of a widget.
class PaintCounter : public QObject {
public:
    long long paints = 0;
    bool eventFilter(QObject*, QEvent* e) override {
        if (e->type() == QEvent::Paint) ++paints;
        return false;
    }
};

struct Designer {
    std::unique_ptr<fd::MainWindow> window;
    fd::SimDocks* docks = nullptr;
    PaintCounter counter;

    explicit Designer(int n) : Designer(generated(n)) {}
    explicit Designer(const formation::Scenario& scenario) : window(std::make_unique<fd::MainWindow>(false)) {
        docks = new fd::SimDocks(window.get());
        window->document()->reset(scenario);
        window->resize(1280, 800);
        window->show();
        QApplication::processEvents();
        window->view()->fitDesign();
        window->view()->viewport()->installEventFilter(&counter);
    }
    static formation::Scenario generated(int n) {
        formation::GenerateOptions g;
        g.robots = n;
        g.seed = 42;
        g.degree = 2;
        return formation::generateScenario(g);
    }
    fd::SimModel* model() const { return docks->model(); }
    fd::canvas::CanvasView* view() const { return window->view(); }
    /// Waits for the complete result (simulation and analysis) and shows t.
    bool settle(int t) { return docks->showTime(t, 120000); }
    /// Waits for the first result of the latest edit (the run; the bounds may still be computing).
    bool settleRun(int t, int timeoutMs = 120000) {
        QElapsedTimer clock;
        clock.start();
        while ((model()->isStale() || !model()->result()) && clock.elapsed() < timeoutMs)
            QApplication::processEvents(QEventLoop::AllEvents, 20);
        if (!model()->result()) return false;
        model()->setTime(t);
        flush();
        return true;
    }
    /// Lets the event loop run what is queued, then paints what is still dirty
    /// synchronously (as the next screen update would).
    void flush() {
        QApplication::processEvents();
        QEvent request(QEvent::UpdateRequest);
        QApplication::sendEvent(window.get(), &request);
    }
};

void BM_PlayFrame(benchmark::State& st) {
    Designer d(static_cast<int>(st.range(0)));
    const int t0 = static_cast<int>(st.range(1));
    if (!d.settleRun(t0)) return st.SkipWithError("the simulation did not finish");
    fd::SimModel* m = d.model();
    d.flush();
    const long long paints0 = d.counter.paints;
    long long frames = 0, replots = 0;
    for (QCustomPlot* plot : d.window->findChildren<QCustomPlot*>())
        QObject::connect(plot, &QCustomPlot::beforeReplot, plot, [&replots] { ++replots; });
    for (auto _ : st) {
        if (m->time() >= m->steps()) {
            st.PauseTiming();
            m->setTime(t0);
            d.flush();
            ++frames;  // the rewind paints once too
            st.ResumeTiming();
        }
        m->step();
        d.flush();
        ++frames;
    }
    st.counters["paints/frame"] = double(d.counter.paints - paints0) / std::max(1LL, frames);
    st.counters["replots/frame"] = double(replots) / std::max(1LL, frames);  // full plot redraws
    st.counters["frames/s"] = benchmark::Counter(double(st.iterations()), benchmark::Counter::kIsRate);
    st.counters["ms/frame"] =
        benchmark::Counter(double(st.iterations()) * 1e-3, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_DragRobot(benchmark::State& st) {
    const int n = static_cast<int>(st.range(0));
    Designer d(n);
    if (!d.settleRun(0)) return st.SkipWithError("the simulation did not finish");
    d.window->setTool(0);  // select
    QWidget* vp = d.view()->viewport();
    fd::canvas::RobotItem* robot = d.window->scene()->robotItem(n / 2);
    const QPoint start = d.view()->mapFromScene(robot->pos());
    auto send = [&](QEvent::Type type, QPoint at, Qt::MouseButton button, Qt::MouseButtons buttons) {
        QMouseEvent e(type, QPointF(at), QPointF(vp->mapToGlobal(at)), button, buttons, Qt::ShiftModifier);
        QApplication::sendEvent(vp, &e);
    };
    send(QEvent::MouseButtonPress, start, Qt::LeftButton, Qt::LeftButton);
    d.flush();
    int results = 0;
    QObject::connect(d.model(), &fd::SimModel::resultChanged, d.model(), [&results] { ++results; });
    const std::uint64_t gen0 = d.model()->worker()->generation();
    double worst = 0;
    long long k = 0, busy = 0;
    QElapsedTimer clock;
    for (auto _ : st) {
        clock.start();
        // A circle of radius 40 px around the press point, 64 moves a turn.
        const double a = 2 * M_PI * double(k++ % 64) / 64.0;
        const QPoint at = start + QPoint(int(std::lround(40 * std::cos(a))), int(std::lround(40 * std::sin(a))));
        send(QEvent::MouseMove, at + QPoint(4, 0), Qt::NoButton, Qt::LeftButton);
        d.flush();
        worst = std::max(worst, clock.nsecsElapsed() * 1e-6);
        busy += d.model()->worker()->isBusy();
    }
    send(QEvent::MouseButtonRelease, start, Qt::LeftButton, Qt::NoButton);
    const std::uint64_t requests = d.model()->worker()->generation() - gen0;
    st.counters["max_ms"] = worst;
    st.counters["results"] = results;
    st.counters["busy"] = double(busy) / std::max<long long>(1, st.iterations());
    st.counters["requests/move"] = double(requests) / std::max<long long>(1, st.iterations());
    st.counters["undo_steps"] = d.window->document()->undoStack()->count();
    st.counters["ms/move"] =
        benchmark::Counter(double(st.iterations()) * 1e-3, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    d.settleRun(0);  // the run of the last move; the window cancels the rest
}

void BM_ShowResult(benchmark::State& st) {
    Designer d(static_cast<int>(st.range(0)));
    if (!d.settle(0)) return st.SkipWithError("the simulation did not finish");
    const fd::SimResultPtr result = d.model()->result();
    d.flush();
    for (auto _ : st) {
        emit d.model()->worker()->resultReady(result);  // as the worker delivers it
        d.flush();
    }
    st.counters["ms/result"] =
        benchmark::Counter(double(st.iterations()) * 1e-3, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

/// An edit (v-bar, alternating) until every check, Theorem 1 included, is on
/// screen: the worker's whole pipeline, the delivery and the repaint.
void BM_EditToChecks(benchmark::State& st) {
    Designer d(static_cast<int>(st.range(0)));
    if (!d.settle(0)) return st.SkipWithError("the simulation did not finish");
    bool flip = false;
    for (auto _ : st) {
        d.window->document()->setParameter(fd::Param::VBar, (flip = !flip) ? 0.16 : 0.15);
        if (!d.settle(0)) return st.SkipWithError("the analysis did not finish");
        d.flush();
    }
}

/// The baseline of BM_EditToChecks: formation::analyze() of the same scenario
/// (what `formation-cli analyze` computes), in the same process.
void BM_AnalyzeSameScenario(benchmark::State& st) {
    const formation::Scenario sc = Designer::generated(static_cast<int>(st.range(0)));
    for (auto _ : st) benchmark::DoNotOptimize(formation::analyze(sc).theorem1Bound);
}

/// An edit (v-bar, alternating) until the Checks dock shows (C1) and (C2) of the edited
/// design: at N x n >= kQuickResultWork the quick result, before the run (which goes on).
void BM_EditToQuickChecks(benchmark::State& st) {
    Designer d(static_cast<int>(st.range(0)));
    if (!d.settleRun(0)) return st.SkipWithError("the simulation did not finish");
    long long quick = 0;
    double inWorker = 0;
    QObject::connect(d.model(), &fd::SimModel::quickResultChanged, d.model(), [&quick] { ++quick; });
    bool flip = false;
    for (auto _ : st) {
        const long long before = quick;
        d.window->document()->setParameter(fd::Param::VBar, (flip = !flip) ? 0.16 : 0.15);
        while (quick == before) QApplication::processEvents(QEventLoop::AllEvents, 5);
        inWorker += d.model()->quickResult()->elapsedMs;
        d.flush();  // the Checks dock has its rows: paint them
    }
    st.counters["worker_ms"] = inWorker / std::max<double>(1, double(st.iterations()));  // the quick stage itself
    d.settleRun(0);
}

/// Opening a generated file (File > Open of a new window): reading and checking it, the
/// canvas items, the fit and the first paint of the window with the robots.
void BM_OpenDesign(benchmark::State& st) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("generated.json"));
    {
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly)) return st.SkipWithError("cannot write the file");
        f.write(QByteArray::fromStdString(formation::toJson(Designer::generated(static_cast<int>(st.range(0))))));
    }
    for (auto _ : st) {
        st.PauseTiming();
        auto window = std::make_unique<fd::MainWindow>(false);
        new fd::SimDocks(window.get());
        window->files()->setQuiet(true);
        window->resize(1280, 800);
        window->show();
        QApplication::processEvents();
        st.ResumeTiming();
        if (!window->files()->openPath(path)) return st.SkipWithError("the file did not open");
        QApplication::processEvents();
        QEvent request(QEvent::UpdateRequest);
        QApplication::sendEvent(window.get(), &request);
        st.PauseTiming();
        window.reset();  // cancels the run
        QApplication::processEvents();
        st.ResumeTiming();
    }
}

void BM_ExportCanvas(benchmark::State& st) {
    Designer d(formation::paperExample());
    if (!d.settle(60)) return st.SkipWithError("the simulation did not finish");
    d.flush();
    QTemporaryDir dir;
    const char* suffix[] = {"png", "svg", "pdf"};
    const QString path = dir.filePath(QStringLiteral("fig07.") + suffix[st.range(0)]);
    for (auto _ : st)
        if (!d.window->files()->exportCanvas(path)) return st.SkipWithError("the export failed");
    st.counters["bytes"] = double(QFileInfo(path).size());
}

}  // namespace

BENCHMARK(BM_ExportCanvas)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PlayFrame)
    ->Args({5, 0})
    ->Args({200, 0})
    ->Args({500, 0})
    ->Args({200, 900})
    ->Args({500, 900})
    ->Args({10000, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_DragRobot)->Arg(200)->Arg(500)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ShowResult)->Arg(200)->Arg(500)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EditToChecks)->Arg(500)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_AnalyzeSameScenario)->Arg(500)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EditToQuickChecks)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_OpenDesign)->Arg(10000)->Iterations(3)->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    QApplication::setStyle(QStyleFactory::create("Fusion"));
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
