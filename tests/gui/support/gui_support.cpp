#include "support/gui_support.hpp"

#include <cmath>

#include <QApplication>
#include <QCoreApplication>
#include <QDir>
#include <QMouseEvent>
#include <QSettings>
#include <QStandardPaths>
#include <QTest>
#include <QThread>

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
    auto w = std::make_unique<gui::MainWindow>();
    w->setDemoDir(dir);
    w->setConfirm([](const QString&) { return true; });
    w->resize(1400, 900);
    w->show();
    if (!QTest::qWaitForWindowExposed(w.get())) qWarning("window not exposed");
    if (!w->openDemo()) return nullptr;
    if (!waitFor([&] { return w->session().hasMap() && w->session().waitIdle(10); }, 60000)) return nullptr;
    return w;
}

namespace {
void send(gui::MainWindow& w, QEvent::Type type, QPointF scene, Qt::MouseButton b, Qt::MouseButtons held) {
    QWidget* vp = w.canvas().viewport();
    const QPointF pos = w.canvas().mapFromScene(scene);
    QMouseEvent e(type, pos, vp->mapToGlobal(pos), b, held, Qt::NoModifier);
    QApplication::sendEvent(vp, &e);
}
}  // namespace

void press(gui::MainWindow& w, QPointF s, Qt::MouseButton b) { send(w, QEvent::MouseButtonPress, s, b, b); }
void move(gui::MainWindow& w, QPointF s, Qt::MouseButtons held) { send(w, QEvent::MouseMove, s, Qt::NoButton, held); }
void release(gui::MainWindow& w, QPointF s, Qt::MouseButton b) { send(w, QEvent::MouseButtonRelease, s, b, Qt::NoButton); }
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
        if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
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
