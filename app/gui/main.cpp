// offroad-planner: the desktop app.
//   offroad-planner [RASTER|PROJECT] [--demo] [--plan] [--screenshot FILE.png]

#include <cstdio>

#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QLocale>
#include <QTimer>
#include <QTranslator>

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

    offroad::gui::MainWindow window;
    window.setDemoDir(OFFROAD_DEMO_DIR);
    if (parser.isSet(shot)) window.resize(1600, 1000);
    window.show();

    const QStringList files = parser.positionalArguments();
    if (parser.isSet(plan)) window.setPlanWhenLoaded(true);
    if (parser.isSet(demo)) {
        if (!window.openDemo()) std::fprintf(stderr, "offroad-planner: %s\n", qPrintable(window.lastError()));
    } else if (!files.isEmpty()) {
        window.openFiles(files);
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
            QApplication::exit(ok ? 0 : 1);
        });
    }
    return QApplication::exec();
}
