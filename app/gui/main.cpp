// offroad-planner: the desktop app.
//   offroad-planner [RASTER|PROJECT] [LAYERS...] [DEM] [--demo] [--plan] [--screenshot FILE.png]
// A missing, unknown or unreadable file argument: one line on stderr, exit status 2.
// Debug: with --screenshot, OFFROAD_SCREENSHOT_HOVER=F (0..1) first zooms the map to the route
// and hovers the elevation profile at F x the route's length (the marker shows on the map).

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QLocale>
#include <QTimer>
#include <QTranslator>

#include "gui/files.hpp"
#include "gui/main_window.hpp"
#include "gui/profile_plot.hpp"
#include "gui/scene_geo.hpp"
#include "gui/session.hpp"
#include "map/map_canvas.hpp"

namespace {

/// The debug hover of --screenshot: the view zoomed to the route, the profile hovered at
/// fraction x its length; false without a route.
bool zoomAndHover(offroad::gui::MainWindow& window, double fraction) {
    const auto& o = window.session().lastOutcome();
    const auto* frame = window.session().frame();
    if (!o || !o->result.ok() || !frame) return false;
    QRectF box;
    for (const auto& seg : o->result.route.segments)
        for (const auto& p : seg.points_m)
            if (const auto sp = offroad::gui::toScene(*frame, p))
                box = box.isNull() ? QRectF(*sp, QSizeF(1, 1))
                                   : box.united(QRectF(*sp, QSizeF(1, 1)));
    if (box.isNull()) return false;
    const double m = 0.15 * std::max(box.width(), box.height());
    window.canvas().fitInView(box.adjusted(-m, -m, m, m), Qt::KeepAspectRatio);
    const auto& samples = o->result.report.samples;
    if (!samples.empty()) window.profilePlot().hoverDistance(fraction * samples.back().distance_m);
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setOrganizationName("offroad-planner");
    QApplication::setApplicationName("offroad-planner");
    QApplication::setApplicationVersion(OFFROAD_VERSION);

    Q_INIT_RESOURCE(offroad_translations);
    QTranslator translator;  // :/i18n/offroad-planner_<lang>.qm, embedded by translations/
    if (translator.load(QLocale(), "offroad-planner", "_", ":/i18n"))
        QApplication::installTranslator(&translator);

    QCommandLineParser parser;
    parser.setApplicationDescription("Offline route planner for off-road vehicles");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(
        "file",
        "A raster map (GeoTIFF, ...), a project (.offroad), vector layers or a DEM "
        "(.hgt, or a one-band non-byte raster with a CRS)",
        "[RASTER|PROJECT] [LAYERS...] [DEM]");
    const QCommandLineOption demo(
        "demo", "Open the bundled demo map with example poses and a keep-out area");
    const QCommandLineOption plan("plan", "Plan once the map is loaded");
    const QCommandLineOption shot(
        "screenshot", "Render the whole window to FILE.png once everything is shown, then exit",
        "FILE.png");
    parser.addOptions({demo, plan, shot});
    parser.process(app);

    // Bad file arguments: one line on stderr and exit 2, before any window shows.
    const QStringList files = parser.positionalArguments();
    const auto fail = [](const QString& message) {
        std::fprintf(stderr, "offroad-planner: error: %s\n",
                     qPrintable(message.section('\n', 0, 0)));
        return 2;
    };
    for (const QString& f : files) {
        if (!QFileInfo::exists(f)) return fail(QStringLiteral("%1: no such file").arg(f));
        if (offroad::gui::fileKind(f) == offroad::gui::FileKind::unknown)
            return fail(QStringLiteral("%1: not a raster, vector layer or project").arg(f));
    }

    offroad::gui::MainWindow window;
    window.setDemoDir(OFFROAD_DEMO_DIR);
    if (parser.isSet(shot)) window.resize(1600, 1000);
    window.show();

    if (parser.isSet(plan)) window.setPlanWhenLoaded(true);
    // A recovery file of a run that did not exit cleanly: restored, it is the document and the
    // map arguments are not opened.
    if (window.offerRecovery()) {
        std::fprintf(
            stderr, "offroad-planner: restoring the unsaved edits of the last session%s\n",
            parser.isSet(demo) || !files.isEmpty() ? " (the map arguments are not opened)" : "");
    } else if (parser.isSet(demo)) {
        if (!window.openDemo()) return fail(window.lastError());
    } else if (!files.isEmpty()) {
        window.openFiles(files);
        if (!window.session().loading() && !window.session().hasMap() &&
            !window.lastError().isEmpty())
            return fail(window.lastError());  // e.g. a raster GDAL cannot open
        // A map given on the command line that fails to load (a broken layer, ...) ends the app.
        QObject::connect(&window.session(), &offroad::gui::Session::mapFailed, &window,
                         [&window](const QString& e) {
                             if (!window.session().hasMap()) {
                                 std::fprintf(stderr, "offroad-planner: error: %s\n",
                                              qPrintable(e.section('\n', 0, 0)));
                                 QApplication::exit(2);
                             }
                         });
    }

    if (parser.isSet(shot)) {
        const QString path = parser.value(shot);
        const auto write = [&window, path](bool settled) {
            if (!settled)
                std::fprintf(stderr, "offroad-planner: not settled in time, screenshot anyway\n");
            const bool ok = window.saveScreenshot(path);
            if (!window.lastError().isEmpty())
                std::fprintf(stderr, "offroad-planner: %s\n", qPrintable(window.lastError()));
            if (ok)
                std::printf("offroad-planner: wrote %s\n",
                            qPrintable(QFileInfo(path).absoluteFilePath()));
            else
                std::fprintf(stderr, "offroad-planner: cannot write %s\n", qPrintable(path));
            QApplication::exit(!ok ? 1 : window.session().hasMap() ? 0 : 2);
        };
        const QByteArray hover = qgetenv("OFFROAD_SCREENSHOT_HOVER");
        window.whenSettled([&window, write, hover](bool settled) {
            if (hover.isEmpty() || !zoomAndHover(window, std::atof(hover.constData()))) {
                write(settled);
                return;
            }
            window.whenSettled(write);  // the tiles of the zoomed view
        });
    }
    return QApplication::exec();
}
