// Qt Test of crash-safe editing (widgets/gui/autosave, project_file versions): the recovery file
// is written within Autosave::kMaxDelayMs of the first unsaved edit even while edits go on, and
// removed when the state equals a saved project and on a clean exit; a corrupt recovery file is
// moved aside with one line; Restore / Discard / Keep by $OFFROAD_RECOVERY; a second instance
// leaves the file alone; the committed fixture of today's project format (version 1) loads and a
// version 99 file is refused naming both versions; a save that fails (RLIMIT_FSIZE) leaves the
// old file byte for byte and is reported; and the issue's acceptance: this binary re-executed as
// a child draws a keep-out area in the demo window, is SIGKILLed 2 s later, and a new window
// restores the area from the recovery file.

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QApplication>
#include <QDateTime>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcessEnvironment>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include "gui/autosave.hpp"
#include "gui/commands.hpp"
#include "gui/project_file.hpp"
#include "support/gui_support.hpp"

using namespace offroad;
using namespace offroad::guitest;

namespace {

constexpr const char* kChildEnv = "OFFROAD_AUTOSAVE_TEST_CHILD";

QString demoDir() {
    return QStringLiteral(OFFROAD_DEMO_DIR);
}

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

bool writeText(const QString& path, const QByteArray& text) {
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(text) == text.size();
}

/// Sets an environment variable for one scope (the recovery dir and answer of one test).
class ScopedEnv {
  public:
    ScopedEnv(const char* name, const QByteArray& value) : name_(name) { qputenv(name_, value); }
    ~ScopedEnv() { qunsetenv(name_); }
    ScopedEnv(const ScopedEnv&) = delete;
    ScopedEnv& operator=(const ScopedEnv&) = delete;

  private:
    const char* name_;
};

/// Files written by this process may not grow beyond limit_bytes while it lives (a full disk);
/// SIGXFSZ ignored so writes fail with EFBIG instead of killing the process.
class FileSizeLimit {
  public:
    explicit FileSizeLimit(rlim_t limit_bytes) {
        getrlimit(RLIMIT_FSIZE, &old_);
        old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
        rlimit small = old_;
        small.rlim_cur = limit_bytes;
        ok_ = setrlimit(RLIMIT_FSIZE, &small) == 0;
    }
    ~FileSizeLimit() {
        setrlimit(RLIMIT_FSIZE, &old_);
        std::signal(SIGXFSZ, old_handler_);
    }
    FileSizeLimit(const FileSizeLimit&) = delete;
    FileSizeLimit& operator=(const FileSizeLimit&) = delete;
    bool ok() const { return ok_; }

  private:
    rlimit old_{};
    void (*old_handler_)(int) = SIG_DFL;
    bool ok_ = false;
};

/// A child process with its stdout on a pipe, started with posix_spawn rather than QProcess: on
/// Linux, Qt 6.4's QProcess forks through glibc's clone() with CLONE_VM, and ThreadSanitizer's
/// clone interceptor then runs its after-fork code in the child on the parent's own memory. That
/// marks this process "after a multi-threaded fork" (it dies at its next thread) and blinds TSan
/// to its locks (false races), so the test could not run under tools/tsan.sh. Killed and reaped
/// on destruction if it still runs.
class SpawnedChild {
  public:
    SpawnedChild(const QString& program, const QProcessEnvironment& env) {
        int fds[2];
        if (pipe2(fds, O_CLOEXEC) != 0) return;
        out_ = fds[0];
        fcntl(out_, F_SETFL, fcntl(out_, F_GETFL) | O_NONBLOCK);
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
        std::vector<std::string> env_text;
        for (const QString& kv : env.toStringList()) env_text.push_back(kv.toStdString());
        std::vector<char*> envp;
        for (auto& kv : env_text) envp.push_back(kv.data());
        envp.push_back(nullptr);
        std::string path = program.toStdString();
        char* argv[] = {path.data(), nullptr};
        started_ = posix_spawn(&pid_, path.c_str(), &actions, nullptr, argv, envp.data()) == 0;
        posix_spawn_file_actions_destroy(&actions);
        close(fds[1]);
    }
    ~SpawnedChild() {
        if (running()) {
            ::kill(pid_, SIGKILL);
            waitpid(pid_, &status_, 0);
        }
        if (out_ >= 0) close(out_);
    }
    SpawnedChild(const SpawnedChild&) = delete;
    SpawnedChild& operator=(const SpawnedChild&) = delete;

    bool started() const { return started_; }
    /// Reaps the child if it has ended; true while it runs.
    bool running() {
        if (!started_ || reaped_) return false;
        reaped_ = waitpid(pid_, &status_, WNOHANG) == pid_;
        return !reaped_;
    }
    /// The next complete line of its stdout (without the newline), if one has arrived.
    std::optional<QByteArray> readLine() {
        char buf[4096];
        for (ssize_t n; out_ >= 0 && (n = read(out_, buf, sizeof buf)) > 0;)
            pending_.append(buf, n);
        const qsizetype end = pending_.indexOf('\n');
        if (end < 0) return std::nullopt;
        QByteArray line = pending_.left(end).trimmed();
        pending_.remove(0, end + 1);
        return line;
    }
    void kill() {
        if (running()) ::kill(pid_, SIGKILL);
    }
    /// Waits up to timeout_ms for the child to end; true if it ended by SIGKILL.
    bool killedWithin(int timeout_ms) {
        QElapsedTimer t;
        t.start();
        while (running() && t.elapsed() < timeout_ms) QTest::qWait(20);
        return reaped_ && WIFSIGNALED(status_) && WTERMSIG(status_) == SIGKILL;
    }

  private:
    pid_t pid_ = -1;
    int out_ = -1;
    int status_ = 0;
    bool started_ = false;
    bool reaped_ = false;
    QByteArray pending_;
};

/// A keep-out square of 80 scene pixels drawn with the keep-out tool (the editing tests' path):
/// three clicks and a double click.
void drawKeepOut(gui::MainWindow& w, QPointF corner) {
    w.setTool(gui::ToolKind::keep_out);
    const QPolygonF sq{corner, corner + QPointF(80, 0), corner + QPointF(80, 80),
                       corner + QPointF(0, 80)};
    for (int i = 0; i < 3; ++i) click(w, sq[i]);
    doubleClick(w, sq[3]);
}

/// The newest area's ring as lon/lat pairs.
QJsonArray lastRingLonLat(gui::MainWindow& w) {
    QJsonArray ring;
    const auto& s = w.session();
    if (s.areas().empty() || !s.frame()) return ring;
    for (const auto& p : s.areas().rbegin()->second.ring_m)
        if (const auto ll = s.frame()->planning_to_wgs84(p.x, p.y))
            ring.append(QJsonArray{ll->x, ll->y});
    return ring;
}

/// The session has a restricted area whose ring is `ring` (lon/lat) within tol_deg.
bool hasKeepOut(const gui::Session& s, const QJsonArray& ring, double tol_deg) {
    for (const auto& [id, a] : s.areas()) {
        if (a.kind != map::FeatureClass::restricted || a.ring_m.size() != std::size_t(ring.size()))
            continue;
        bool same = true;
        for (std::size_t i = 0; i < a.ring_m.size() && same; ++i) {
            const auto ll = s.frame()->planning_to_wgs84(a.ring_m[i].x, a.ring_m[i].y);
            const QJsonArray want = ring.at(qsizetype(i)).toArray();
            same = ll && std::abs(ll->x - want.at(0).toDouble()) <= tol_deg &&
                   std::abs(ll->y - want.at(1).toDouble()) <= tol_deg;
        }
        if (same) return true;
    }
    return false;
}

/// The child of killedAppRestoresTheArea: the demo window, one keep-out area drawn, its ring
/// printed as "drawn <json>", then the event loop until it is killed.
int runChild() {
    isolateSettings();
    auto w = openDemoWindow();
    if (!w) {
        std::fprintf(stdout, "failed: demo window\n");
        return 1;
    }
    const std::size_t before = w->session().areas().size();
    drawKeepOut(*w, QPointF(900, 300));
    if (w->session().areas().size() != before + 1) {
        std::fprintf(stdout, "failed: no area drawn\n");
        return 1;
    }
    const qint64 drawn_ms = QDateTime::currentMSecsSinceEpoch();
    const QByteArray ring = QJsonDocument(lastRingLonLat(*w)).toJson(QJsonDocument::Compact);
    std::fprintf(stdout, "drawn %lld %s\n", static_cast<long long>(drawn_ms), ring.constData());
    std::fflush(stdout);
    return QApplication::exec();
}

}  // namespace

class TestAutosave : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        isolateSettings();
        QVERIFY(tmp_.isValid());
    }

    void recoveryFileWithinTheCapThenRemovedWhenSaved() {
        ScopedEnv dir("OFFROAD_RECOVERY_DIR", tmp_.filePath("cap").toUtf8());
        OFFROAD_OPEN_DEMO_WINDOW(w);
        const QString path = w->autosave().path();
        QCOMPARE(path, QDir(tmp_.filePath("cap")).absoluteFilePath("recovery.offroad"));
        QVERIFY(w->autosave().active());
        // The demo as opened is not an unsaved edit: no recovery file.
        QTest::qWait(gui::Autosave::kDebounceMs + 300);
        QVERIFY(!QFile::exists(path));
        QVERIFY(!w->autosave().modified());

        // Edits every 300 ms, so the debounce alone would never fire: the file still appears by
        // the cap after the first edit.
        auto& s = w->session();
        const auto start = *s.pose(gui::PoseRole::start);
        QElapsedTimer t;
        t.start();
        qint64 first_seen = -1;
        for (int i = 1; i <= 25 && first_seen < 0; ++i) {
            auto p = start;
            p.position_m.x += 0.5 * i;
            s.undoStack()->push(new gui::SetPoseCommand(s, gui::PoseRole::start, p));
            waitFor([&] { return QFile::exists(path); }, 300);
            if (QFile::exists(path)) first_seen = t.elapsed();
        }
        QVERIFY2(first_seen >= 0, "no recovery file while editing");
        QVERIFY2(first_seen <= gui::Autosave::kMaxDelayMs + 500,
                 qPrintable(QString("first write %1 ms after the first edit").arg(first_seen)));
        QVERIFY2(first_seen >= gui::Autosave::kMaxDelayMs - 100,
                 qPrintable(QString("written %1 ms after the first edit, before the cap while "
                                    "edits went on")
                                .arg(first_seen)));
        QVERIFY(w->autosave().flush());  // the last edit's state, not waiting for the timer
        const auto rec = gui::readProject(path);
        QVERIFY(rec);
        const auto back = gui::poseFromJson(*s.frame(), rec->json["start"]);
        QVERIFY(back &&
                std::abs(back->position_m.x - s.pose(gui::PoseRole::start)->position_m.x) < 1e-6);

        // Saved: removed at once; one edit brings it back; undoing it to the saved state removes
        // it.
        QVERIFY(w->saveProject(tmp_.filePath("cap/saved.offroad")));
        QVERIFY(!QFile::exists(path));
        QVERIFY(!w->autosave().modified());
        drawKeepOut(*w, QPointF(900, 300));
        QVERIFY(w->autosave().modified());
        QVERIFY(waitFor([&] { return QFile::exists(path); }, gui::Autosave::kMaxDelayMs + 500));
        s.undoStack()->undo();
        QVERIFY(waitFor([&] { return !QFile::exists(path); }, gui::Autosave::kMaxDelayMs + 500));
        drawKeepOut(*w, QPointF(700, 300));
        QVERIFY(w->autosave().flush());
        QVERIFY(QFile::exists(path));
        w.reset();  // a clean exit
        QVERIFY(!QFile::exists(path));
    }

    void recoveryAnswersAndASecondInstance() {
        ScopedEnv dir("OFFROAD_RECOVERY_DIR", tmp_.filePath("answers").toUtf8());
        QString path;
        {  // a recovery file with an unsaved area, left by a window that never exits cleanly
            OFFROAD_OPEN_DEMO_WINDOW(w);
            drawKeepOut(*w, QPointF(900, 300));
            QVERIFY(w->autosave().flush());
            path = w->autosave().path();
            // A second instance meanwhile: inactive, it neither recovers nor writes.
            gui::Autosave second(w->session());
            QVERIFY(!second.active());
            QVERIFY(!second.hasRecovery());
            QVERIFY(!second.flush());
            const QByteArray bytes = readAll(path);
            QVERIFY(QFile::copy(path, path + ".copy"));
            w.reset();
            QVERIFY(!QFile::exists(path));
            QVERIFY(QFile::rename(path + ".copy", path));
            QCOMPARE(readAll(path), bytes);
        }
        const QByteArray bytes = readAll(path);
        {  // keep: held — edits do not overwrite it and the exit leaves it
            ScopedEnv answer("OFFROAD_RECOVERY", "keep");
            OFFROAD_OPEN_DEMO_WINDOW(w);
            QVERIFY(w->autosave().hasRecovery());
            QVERIFY(!w->offerRecovery());
            drawKeepOut(*w, QPointF(700, 300));
            QTest::qWait(gui::Autosave::kMaxDelayMs + 300);
            QCOMPARE(readAll(path), bytes);
        }
        QCOMPARE(readAll(path), bytes);
        {  // an unknown answer keeps it too, with one line saying what is expected
            ScopedEnv answer("OFFROAD_RECOVERY", "maybe");
            gui::MainWindow w;
            QVERIFY(!w.offerRecovery());
            QVERIFY2(w.lastError().contains("OFFROAD_RECOVERY=maybe"), qPrintable(w.lastError()));
        }
        QCOMPARE(readAll(path), bytes);
        {  // discard: removed
            ScopedEnv answer("OFFROAD_RECOVERY", "discard");
            gui::MainWindow w;
            QVERIFY(w.autosave().hasRecovery());
            QVERIFY(!w.offerRecovery());
            QVERIFY(!QFile::exists(path));
        }
    }

    void corruptRecoveryFileIsMovedAside() {
        ScopedEnv dir("OFFROAD_RECOVERY_DIR", tmp_.filePath("corrupt").toUtf8());
        ScopedEnv answer("OFFROAD_RECOVERY", "restore");
        const QString path = QDir(tmp_.filePath("corrupt")).absoluteFilePath("recovery.offroad");
        QVERIFY(QDir().mkpath(tmp_.filePath("corrupt")));
        const QByteArray garbage = "{\"format\": \"offroad-planner-project\", \"raster\": [tru";
        QVERIFY(writeText(path, garbage));
        gui::MainWindow w;
        QVERIFY(!w.offerRecovery());
        QVERIFY(!QFile::exists(path));
        const QStringList aside =
            QDir(tmp_.filePath("corrupt")).entryList({"recovery.offroad.corrupt-*"}, QDir::Files);
        QCOMPARE(aside.size(), 1);
        QCOMPARE(readAll(tmp_.filePath("corrupt/" + aside.front())), garbage);
        QVERIFY2(w.lastError().contains(path) && w.lastError().contains(aside.front()) &&
                     !w.lastError().contains('\n'),
                 qPrintable(w.lastError()));
        QVERIFY(!w.session().loading() && !w.session().hasMap());
    }

    void restoreWithoutItsMapKeepsTheFile() {
        ScopedEnv dir("OFFROAD_RECOVERY_DIR", tmp_.filePath("nomap").toUtf8());
        ScopedEnv answer("OFFROAD_RECOVERY", "restore");
        QVERIFY(QDir().mkpath(tmp_.filePath("nomap")));
        const QString path = QDir(tmp_.filePath("nomap")).absoluteFilePath("recovery.offroad");
        const QByteArray text = R"({"format": "offroad-planner-project", "version": 1,
            "raster": "/nonexistent/unmounted/base.tif", "layers": []})";
        QVERIFY(writeText(path, text));
        {
            gui::MainWindow w;
            QVERIFY(!w.offerRecovery());
            QVERIFY2(
                w.lastError().contains("kept for the next start") && w.lastError().contains(path),
                qPrintable(w.lastError()));
            QVERIFY(w.autosave().hasRecovery());
        }
        QCOMPARE(readAll(path), text);  // neither removed by the exit nor rewritten
    }

    void fixtureOfTodaysFormatLoads() {
        if (!QDir(demoDir()).exists("base.tif")) QSKIP("demo map not built");
        // The fixture names the demo map as demo/...: a temporary copy next to a link to it.
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QVERIFY(QFile::link(demoDir(), dir.filePath("demo")));
        const QString fixture = dir.filePath("v1_demo.offroad");
        QVERIFY(QFile::copy(QStringLiteral(OFFROAD_TEST_DATA_DIR) + "/projects/v1_demo.offroad",
                            fixture));
        const auto project = gui::readProject(fixture);
        QVERIFY(project);
        QCOMPARE(project->json["version"].toInt(), 1);
        QCOMPARE(project->layers.size(), 6);
        QVERIFY(project->objective == terrain::Objective::time);

        gui::MainWindow w;
        w.setConfirm([](const QString&) { return true; });
        w.show();
        w.openFiles({fixture});
        QVERIFY(waitFor([&] { return w.session().hasMap() && w.session().waitIdle(10); }, 60000));
        const auto& s = w.session();
        QCOMPARE(s.rasterPath(), dir.filePath("demo/base.tif"));
        QCOMPARE(s.areas().size(), std::size_t{2});
        const auto& keep_out = s.areas().begin()->second;
        const auto& passable = s.areas().rbegin()->second;
        QCOMPARE(keep_out.kind, map::FeatureClass::restricted);
        QCOMPARE(passable.kind, map::FeatureClass::passable);
        QCOMPARE(keep_out.ring_m.size(), std::size_t{4});
        QCOMPARE(passable.ring_m.size(), std::size_t{3});
        // The fixture's numbers, written out here (not read back through the reader).
        QVERIFY(hasKeepOut(s,
                           QJsonArray{QJsonArray{20.5008, -34.0002}, QJsonArray{20.5010, -34.0002},
                                      QJsonArray{20.5010, -34.0004}, QJsonArray{20.5008, -34.0004}},
                           1e-9));
        const auto pll = s.frame()->planning_to_wgs84(passable.ring_m[1].x, passable.ring_m[1].y);
        QVERIFY(pll && std::abs(pll->x - 20.5003) < 1e-9 && std::abs(pll->y + 34.0010) < 1e-9);
        const auto& start = s.pose(gui::PoseRole::start);
        const auto& goal = s.pose(gui::PoseRole::goal);
        QVERIFY(start && goal);
        const auto sll = s.frame()->planning_to_wgs84(start->position_m.x, start->position_m.y);
        QVERIFY(std::abs(sll->x - 20.4998546) < 1e-9 && std::abs(sll->y + 33.9988942) < 1e-9);
        QVERIFY(start->bearing_deg && std::abs(*start->bearing_deg - 154.8) < 1e-9);
        QVERIFY(!goal->bearing_deg);
        QCOMPARE(s.settings().profile.name, std::string("car4x4"));
        // Opened, not edited: clean and nothing to recover.
        QVERIFY(s.undoStack()->isClean());
        QVERIFY(!w.autosave().modified());
    }

    void newerVersionIsRefused() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QJsonObject o = QJsonDocument::fromJson(readAll(QStringLiteral(OFFROAD_TEST_DATA_DIR) +
                                                        "/projects/v1_demo.offroad"))
                            .object();
        QVERIFY(!o.isEmpty());
        o["version"] = 99;
        const QString v99 = dir.filePath("v99.offroad");
        QVERIFY(writeText(v99, QJsonDocument(o).toJson()));
        gui::ProjectReadError err = gui::ProjectReadError::none;
        QString message;
        QVERIFY(!gui::readProject(v99, &err, &message));
        QCOMPARE(err, gui::ProjectReadError::newer_version);
        QCOMPARE(message, v99 +
                              ": project format version 99 is newer than this offroad-planner "
                              "reads (version 1); open it with a newer offroad-planner");
        gui::MainWindow w;
        w.openFiles({v99});
        QCOMPARE(w.lastError(), message);
        QVERIFY(!w.session().loading() && !w.session().hasMap());

        // Not a version number: not a project. No version at all: version 1.
        for (const QJsonValue& bad : {QJsonValue("2"), QJsonValue(0), QJsonValue(1.5)}) {
            o["version"] = bad;
            QVERIFY(writeText(v99, QJsonDocument(o).toJson()));
            QVERIFY(!gui::readProject(v99, &err, &message));
            QCOMPARE(err, gui::ProjectReadError::not_a_project);
            QVERIFY2(message.startsWith(v99 + ": \"version\""), qPrintable(message));
        }
        o.remove("version");
        QVERIFY(writeText(v99, QJsonDocument(o).toJson()));
        QVERIFY(gui::readProject(v99, &err, &message));
        QCOMPARE(err, gui::ProjectReadError::none);
    }

    void failedSaveKeepsTheOldFile() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString path = dir.filePath("p.offroad");
        const QByteArray old = "{\"format\": \"offroad-planner-project\", \"version\": 1}\n";
        QVERIFY(writeText(path, old));
        // Larger than the limit by far (direct writes) and by a little (one buffer's worth).
        for (const int padding : {20000, 1500}) {
            const QJsonObject big{{"format", "offroad-planner-project"},
                                  {"padding", QString(padding, QChar('x'))}};
            bool wrote = true;
            {
                FileSizeLimit limit(1024);
                QVERIFY(limit.ok());
                wrote = gui::writeProject(big, path);
            }
            QVERIFY2(!wrote, qPrintable(QString("%1 bytes of padding").arg(padding)));
            QCOMPARE(readAll(path), old);
            QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{"p.offroad"});
        }
        const QJsonObject big{{"format", "offroad-planner-project"},
                              {"padding", QString(20000, QChar('x'))}};
        QVERIFY(gui::writeProject(big, path));  // the same write without the limit succeeds
        QVERIFY(readAll(path).size() > 20000);

        // The window's save: an error line, not marked saved, not a recent file.
        ScopedEnv rec("OFFROAD_RECOVERY_DIR", dir.filePath("rec").toUtf8());
        OFFROAD_OPEN_DEMO_WINDOW(w);
        drawKeepOut(*w, QPointF(900, 300));
        const QByteArray before = readAll(path);
        bool saved = true;
        {
            FileSizeLimit limit(1024);
            QVERIFY(limit.ok());
            saved = w->saveProject(path);
        }
        QVERIFY(!saved);
        QCOMPARE(readAll(path), before);
        QVERIFY2(w->lastError().contains(path), qPrintable(w->lastError()));
        QVERIFY(w->autosave().modified());
        QVERIFY(!w->recentFiles().contains(QFileInfo(path).absoluteFilePath()));
        QVERIFY(w->saveProject(path));
        QVERIFY(!w->autosave().modified());
    }

    void killedAppRestoresTheArea() {
        if (!QDir(demoDir()).exists("base.tif")) QSKIP("demo map not built");
        const QString rec_dir = tmp_.filePath("kill");
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(kChildEnv, "1");
        env.insert("OFFROAD_RECOVERY_DIR", rec_dir);
        env.insert("QT_QPA_PLATFORM", "offscreen");
        SpawnedChild child(QCoreApplication::applicationFilePath(), env);
        QVERIFY(child.started());
        QByteArray line;
        QVERIFY(waitFor(
            [&] {
                while (const auto l = child.readLine()) {
                    line = *l;
                    if (line.startsWith("drawn ") || line.startsWith("failed")) return true;
                }
                return !child.running();
            },
            120000));
        QVERIFY2(line.startsWith("drawn "), line.constData());
        const QList<QByteArray> fields = line.split(' ');
        QCOMPARE(fields.size(), 3);
        const qint64 drawn_ms = fields[1].toLongLong();
        const QJsonArray ring = QJsonDocument::fromJson(fields[2]).array();
        QCOMPARE(ring.size(), 4);
        // 2 s after the draw (the child's clock is ours), then SIGKILL.
        const qint64 wait_ms = drawn_ms + 2000 - QDateTime::currentMSecsSinceEpoch();
        QVERIFY2(wait_ms > 0, "the child's line came more than 2 s after the draw");
        QTest::qWait(int(wait_ms));
        child.kill();  // SIGKILL: no destructor, no clean exit
        QVERIFY2(child.killedWithin(10000), "the child did not end by SIGKILL");
        const QString path = QDir(rec_dir).absoluteFilePath("recovery.offroad");
        QVERIFY2(QFile::exists(path), "the killed child left no recovery file");

        ScopedEnv dir("OFFROAD_RECOVERY_DIR", rec_dir.toUtf8());
        ScopedEnv answer("OFFROAD_RECOVERY", "restore");
        gui::MainWindow w;
        w.setDemoDir(demoDir());
        w.show();
        QVERIFY(w.autosave().hasRecovery());
        QVERIFY(w.offerRecovery());
        QVERIFY(waitFor([&] { return w.session().hasMap() && w.session().waitIdle(10); }, 60000));
        const auto& s = w.session();
        QCOMPARE(s.rasterPath(), QDir(demoDir()).absoluteFilePath("base.tif"));
        QVERIFY2(hasKeepOut(s, ring, 1e-6), line.constData());
        QCOMPARE(s.areas().size(), std::size_t{2});  // the demo's own keep-out area too
        QVERIFY(s.pose(gui::PoseRole::start) && s.pose(gui::PoseRole::goal));
        // Never saved: modified, and the recovery file stays until it is saved or the app exits.
        QVERIFY(!s.undoStack()->isClean());
        QVERIFY(w.autosave().modified());
        QVERIFY(!w.autosave().hasRecovery());
        QVERIFY(w.autosave().flush());
        QVERIFY(QFile::exists(path));
    }

  private:
    QTemporaryDir tmp_;
};

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    app.setAttribute(Qt::AA_Use96Dpi, true);
    if (qEnvironmentVariableIsSet(kChildEnv)) return runChild();
    TestAutosave test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_autosave.moc"
