// offroad-planner: the desktop app.
//   offroad-planner [RASTER|PROJECT] [LAYERS...] [--demo] [--plan] [--screenshot FILE.png]
// A missing, unknown or unreadable file argument: one line on stderr, exit status 2.

#include <cstdio>

#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QLocale>
#include <QTimer>
#include <QTranslator>

#include "gui/files.hpp"
#include "gui/main_window.hpp"
#include "gui/session.hpp"

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setOrganizationName("offroad-planner");
    QApplication::setApplicationName("offroad-planner");
    QApplication::setApplicationVersion(OFFROAD_VERSION);

    Q_INIT_RESOURCE(offroad_translations);
    QTranslator translator;  // :/i18n/offroad-planner_<lang>.qm, embedded by translations/
    if (translator.load(QLocale(), "offroad-planner", "_", ":/i18n")) QApplication::installTranslator(&translator);

    QCommandLineParser parser;
    parser.setApplicationDescription("Offline route planner for off-road vehicles");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument("file", "A raster map (GeoTIFF, ...), a project (.offroad) or vector layers",
                                 "[RASTER|PROJECT] [LAYERS...]");
    const QCommandLineOption demo("demo", "Open the bundled demo map with example poses and a keep-out area");
    const QCommandLineOption plan("plan", "Plan once the map is loaded");
    const QCommandLineOption shot("screenshot", "Render the whole window to FILE.png once everything is shown, then exit",
                                  "FILE.png");
    parser.addOptions({demo, plan, shot});
    parser.process(app);

    // Bad file arguments: one line on stderr and exit 2, before any window shows.
    const QStringList files = parser.positionalArguments();
    const auto fail = [](const QString& message) {
        std::fprintf(stderr, "offroad-planner: error: %s\n", qPrintable(message.section('\n', 0, 0)));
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
    if (parser.isSet(demo)) {
        if (!window.openDemo()) return fail(window.lastError());
    } else if (!files.isEmpty()) {
        window.openFiles(files);
        if (!window.session().loading() && !window.session().hasMap() && !window.lastError().isEmpty())
            return fail(window.lastError());  // e.g. a raster GDAL cannot open
        // A map given on the command line that fails to load (a broken layer, ...) ends the app.
        QObject::connect(&window.session(), &offroad::gui::Session::mapFailed, &window, [&window](const QString& e) {
            if (!window.session().hasMap()) {
                std::fprintf(stderr, "offroad-planner: error: %s\n", qPrintable(e.section('\n', 0, 0)));
                QApplication::exit(2);
            }
        });
    }

    if (parser.isSet(shot)) {
        const QString path = parser.value(shot);
        window.whenSettled([&window, path](bool settled) {
            if (!settled) std::fprintf(stderr, "offroad-planner: not settled in time, screenshot anyway\n");
            const bool ok = window.saveScreenshot(path);
            if (!window.lastError().isEmpty())
                std::fprintf(stderr, "offroad-planner: %s\n", qPrintable(window.lastError()));
            if (ok) std::printf("offroad-planner: wrote %s\n", qPrintable(QFileInfo(path).absoluteFilePath()));
            else std::fprintf(stderr, "offroad-planner: cannot write %s\n", qPrintable(path));
            QApplication::exit(!ok ? 1 : window.session().hasMap() ? 0 : 2);
        });
    }
    return QApplication::exec();
}
