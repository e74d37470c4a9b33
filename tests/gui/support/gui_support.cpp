#include "support/gui_support.hpp"

#include <cmath>
#include <cstdlib>

#include <QAbstractItemView>
#include <QApplication>
#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QLineEdit>
#include <QMouseEvent>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QTest>
#include <QThread>
#include <QTimer>
#include <QWheelEvent>

#include "gui/scene_geo.hpp"
#include "map/map_canvas.hpp"

namespace offroad::guitest {

void isolateSettings() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("offroad-planner-tests");
    QCoreApplication::setApplicationName(QCoreApplication::applicationName() + "-test");
    QSettings().clear();
}

bool waitFor(const std::function<bool()>& pred, int timeout_ms) {
    QElapsedTimer t;
    t.start();
    while (!pred()) {
        if (t.elapsed() > timeout_ms) return pred();
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        QThread::msleep(2);
    }
    return true;
}

std::unique_ptr<gui::MainWindow> openDemoWindow() {
    const QString dir = QStringLiteral(OFFROAD_DEMO_DIR);
    if (!QDir(dir).exists("base.tif")) {
        qWarning("demo map missing in %s", qPrintable(dir));
        return nullptr;
    }
    // From here on the demo exists: anything that keeps it from loading is a failure.
    const auto fail = [](const QString& why) -> std::unique_ptr<gui::MainWindow> {
        QTest::qFail(qPrintable(why), __FILE__, __LINE__);
        return nullptr;
    };
    auto w = std::make_unique<gui::MainWindow>();
    w->setDemoDir(dir);
    w->setConfirm([](const QString&) { return true; });
    w->resize(1400, 900);
    w->show();
    if (!QTest::qWaitForWindowExposed(w.get())) qWarning("window not exposed");
    if (!w->openDemo())
        return fail("openDemo() refused the demo map in " + dir + ": " + w->lastError());
    if (!waitFor([&] { return w->session().hasMap() && w->session().waitIdle(10); }, 60000))
        return fail(w->session().hasMap()
                        ? "the demo map did not settle within 60 s"
                        : "the demo map did not load within 60 s: " + w->lastError());
    return w;
}

namespace {
void send(gui::MainWindow& w, QEvent::Type type, QPointF scene, Qt::MouseButton b,
          Qt::MouseButtons held) {
    QWidget* vp = w.canvas().viewport();
    const QPointF pos = w.canvas().mapFromScene(scene);
    QMouseEvent e(type, pos, vp->mapToGlobal(pos), b, held, Qt::NoModifier);
    QApplication::sendEvent(vp, &e);
}
}  // namespace

void press(gui::MainWindow& w, QPointF s, Qt::MouseButton b) {
    send(w, QEvent::MouseButtonPress, s, b, b);
}
void move(gui::MainWindow& w, QPointF s, Qt::MouseButtons held) {
    send(w, QEvent::MouseMove, s, Qt::NoButton, held);
}
void release(gui::MainWindow& w, QPointF s, Qt::MouseButton b) {
    send(w, QEvent::MouseButtonRelease, s, b, Qt::NoButton);
}
void click(gui::MainWindow& w, QPointF s) {
    move(w, s, Qt::NoButton);
    press(w, s);
    release(w, s);
}
void doubleClick(gui::MainWindow& w, QPointF s) {
    click(w, s);
    send(w, QEvent::MouseButtonDblClick, s, Qt::LeftButton, Qt::LeftButton);
    release(w, s);
}
void drag(gui::MainWindow& w, QPointF from, QPointF to, int steps) {
    move(w, from, Qt::NoButton);
    press(w, from);
    for (int i = 1; i <= steps; ++i) move(w, from + (to - from) * (double(i) / steps));
    release(w, to);
}

void wheel(gui::MainWindow& w, QPointF scene, int steps) {
    QWidget* vp = w.canvas().viewport();
    const QPointF pos = w.canvas().mapFromScene(scene);
    move(w, scene, Qt::NoButton);
    for (int i = 0; i < std::abs(steps); ++i) {
        QWheelEvent e(pos, vp->mapToGlobal(pos), QPoint(), QPoint(0, steps > 0 ? 120 : -120),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(vp, &e);
    }
}

QPoint viewPos(gui::MainWindow& w, QPointF scene) {
    return w.canvas().mapFromScene(scene);
}

std::shared_ptr<bool> answerFileDialog(const QString& dir, const QString& names, int timeout_ms) {
    auto done = std::make_shared<bool>(false);
    auto* timer = new QTimer;
    auto elapsed = std::make_shared<QElapsedTimer>();
    elapsed->start();
    QObject::connect(timer, &QTimer::timeout, [timer, done, elapsed, dir, names, timeout_ms] {
        auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
        if (!dialog || !dialog->isVisible()) {
            if (elapsed->elapsed() > timeout_ms) timer->deleteLater();
            return;
        }
        timer->stop();
        timer->deleteLater();
        auto* edit = dialog->findChild<QLineEdit*>("fileNameEdit");
        if (!edit) {
            qWarning("file dialog without a file name field");
            dialog->reject();
            return;
        }
        // Fills the field and presses Enter. The text is set rather than typed key by key: typed
        // text pops up the name completer once the (asynchronous) directory listing has loaded,
        // and that popup takes the Enter, which made the answer racy.
        // The dialog also mirrors the list's selection into the field: let the (asynchronous)
        // directory listing load first, so that selection holds every file named.
        auto listed = [dialog] {
            for (auto* view : dialog->findChildren<QAbstractItemView*>())
                if (view->isVisible() && view->model() &&
                    view->model()->rowCount(view->rootIndex()) > 0)
                    return true;
            return false;
        };
        auto type = [dialog, edit, listed](const QString& text, bool closes) {
            for (int i = 0; i < 100 && !listed(); ++i) QTest::qWait(20);
            QTest::qWait(50);
            edit->setFocus();
            edit->setText(text);
            for (int i = 0; i < 5; ++i) {
                QTest::keyClick(edit, Qt::Key_Return);
                if (closes ? !dialog->isVisible() : edit->text().isEmpty()) return;
                QTest::qWait(50);
            }
        };
        if (!dir.isEmpty()) type(dir, false);
        const QStringList many =
            names.startsWith('"') ? names.split('"', Qt::SkipEmptyParts) : QStringList();
        if (many.size() > 1) {
            // Several files: click the first in the list, Ctrl+click the others, click Open.
            // (Typing "a" "b" into the field loses a name when the dialog mirrors its selection
            // back.)
            QAbstractItemView* view = nullptr;
            auto find = [&view](const QString& name) {
                const auto found =
                    view->model()->match(view->model()->index(0, 0, view->rootIndex()),
                                         Qt::DisplayRole, name.trimmed(), 1, Qt::MatchExactly);
                return found.isEmpty() ? QModelIndex() : found.front();
            };
            for (int i = 0; i < 150; ++i) {  // the new directory's listing loads asynchronously
                for (auto* v :
                     dialog
                         ->findChildren<QAbstractItemView*>()) {  // the file list, not the sidebar
                    if (!v->isVisible() || !v->model() || v->model()->rowCount(v->rootIndex()) == 0)
                        continue;
                    view = v;
                    if (find(many.front()).isValid()) break;
                    view = nullptr;
                }
                if (view) break;
                QTest::qWait(20);
            }
            QTest::qWait(50);
            int clicked = 0;
            for (const QString& name : many) {
                if (name.trimmed().isEmpty() || !view) continue;
                const QModelIndex at = find(name);
                if (!at.isValid()) continue;
                view->scrollTo(at);
                QTest::mouseClick(view->viewport(), Qt::LeftButton,
                                  clicked == 0 ? Qt::NoModifier : Qt::ControlModifier,
                                  view->visualRect(at).center());
                ++clicked;
            }
            if (auto* box = dialog->findChild<QDialogButtonBox*>("buttonBox"))
                for (QAbstractButton* b : box->buttons())
                    if (box->buttonRole(b) == QDialogButtonBox::AcceptRole)
                        QTest::mouseClick(b, Qt::LeftButton);
        } else {
            type(names, true);
        }
        *done = true;
        if (dialog->isVisible()) {  // the dialog did not take it: do not hang the test
            qWarning("file dialog in %s did not accept %s (its field: %s)",
                     qPrintable(dialog->directory().absolutePath()), qPrintable(names),
                     qPrintable(edit->text()));
            dialog->reject();
            *done = false;
        }
    });
    timer->start(20);
    return done;
}

QString screenshot(QWidget& w, const QString& name) {
    QString dir = qEnvironmentVariable("OFFROAD_SCREENSHOT_DIR");
    if (dir.isEmpty()) dir = QDir::temp().filePath("offroad-gui-screenshots");
    QDir().mkpath(dir);
    const QString path = QDir(dir).filePath(name + ".png");
    if (!w.grab().save(path, "PNG")) return {};
    qInfo("screenshot %s", qPrintable(path));
    return path;
}

QPointF sceneOf(gui::MainWindow& w, geo::XY p) {
    const auto s = gui::toScene(*w.session().frame(), p);
    return s ? *s : QPointF();
}

bool inside(const geo::Ring& ring, geo::XY p) {
    bool in = false;
    const std::size_t n = ring.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const auto& a = ring[i];
        const auto& b = ring[j];
        if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x)
            in = !in;
    }
    return in;
}

std::vector<geo::XY> densify(const route::Route& route, double step_m) {
    std::vector<geo::XY> out;
    for (const auto& seg : route.segments) {
        for (std::size_t i = 0; i + 1 < seg.points_m.size(); ++i) {
            const auto& a = seg.points_m[i];
            const auto& b = seg.points_m[i + 1];
            const double len = std::hypot(b.x - a.x, b.y - a.y);
            const int n = std::max(1, static_cast<int>(std::ceil(len / step_m)));
            for (int k = 0; k < n; ++k) {
                const double t = double(k) / n;
                out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
            }
        }
        if (!seg.points_m.empty()) out.push_back(seg.points_m.back());
    }
    return out;
}

int pointsInside(const route::Route& route, const geo::Ring& ring) {
    int n = 0;
    for (const auto& p : densify(route)) n += inside(ring, p) ? 1 : 0;
    return n;
}

}  // namespace offroad::guitest
