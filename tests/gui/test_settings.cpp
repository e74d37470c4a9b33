// The Vehicle & planner dock: every option of `offroad-plan plan` has a widget (its tooltip
// names the option), the comfort clearance is edited with its unit, reaches the planner's
// parameters through the Session and is kept in QSettings across windows; the time limit goes
// down to a millisecond.

#include <QAbstractSpinBox>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QSettings>
#include <QSignalSpy>
#include <QTest>

#include "gui/vehicle_dock.hpp"
#include "support/gui_support.hpp"

using namespace offroad;
using namespace offroad::guitest;

class TestSettings : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { isolateSettings(); }

    void everyCliPlanOptionHasAWidget() {
        gui::VehicleDock dock;
        QStringList tips;
        for (const auto* wdg : dock.findChildren<QWidget*>())
            if (qobject_cast<const QAbstractSpinBox*>(wdg) || qobject_cast<const QCheckBox*>(wdg) ||
                qobject_cast<const QComboBox*>(wdg))
                tips << wdg->toolTip();
        const QString all = tips.join('\n');
        // app/cli/plan_command.cpp's planner and vehicle options (map inputs are the Layers dock's).
        for (const char* opt : {"--vehicle", "--wheelbase", "--max-steer", "--min-radius", "--width", "--margin",
                                "--reverse", "--clearance", "--comfort-clearance", "--comfort-detour", "--no-trails", "--trail-method",
                                "--search", "--cell-size", "--time-limit", "--offroad-cost", "--drivable"})
            QVERIFY2(all.contains(QLatin1String(opt)), opt);
    }

    void comfortClearanceIsEditedAppliedAndKept() {
        QSettings().clear();
        {
            gui::MainWindow w;
            w.show();
            auto* comfort = w.vehicleDock().findChild<QDoubleSpinBox*>("comfortClearance");
            QVERIFY(comfort);
            QCOMPARE(comfort->value(), 2.0);  // the core's default
            QCOMPARE(gui::PlannerSettings{}.toParams().comfort_clearance_m, planner::PlannerParams{}.comfort_clearance_m);
            QCOMPARE(comfort->suffix(), QStringLiteral(" m"));
            QVERIFY(comfort->minimum() == 0.0);
            QCOMPARE(comfort->specialValueText(), QStringLiteral("Off"));
            QVERIFY(comfort->isEnabled());

            // Typing a value (Enter commits it): the dock reports it, the Session plans with it.
            QSignalSpy edited(&w.vehicleDock(), &gui::VehicleDock::settingsEdited);
            comfort->setFocus();
            comfort->selectAll();
            QTest::keyClicks(comfort, "3.5");
            QTest::keyClick(comfort, Qt::Key_Return);
            QCOMPARE(comfort->value(), 3.5);
            QVERIFY(edited.count() >= 1);
            QCOMPARE(w.session().settings().comfort_clearance_m, 3.5);
            QCOMPARE(w.session().settings().toParams().comfort_clearance_m, 3.5);

            // 0 turns it off: shown as "Off", passed on as 0 (the core's "off").
            comfort->setValue(0.0);
            QCOMPARE(comfort->text(), QStringLiteral("Off"));
            QCOMPARE(w.session().settings().toParams().comfort_clearance_m, 0.0);
            comfort->setValue(2.75);
            QCOMPARE(w.session().settings().comfort_clearance_m, 2.75);
        }
        // Kept in QSettings: a new window (and PlannerSettings::load) start with it.
        QCOMPARE(gui::PlannerSettings::load(QSettings()).comfort_clearance_m, 2.75);
        gui::MainWindow w2;
        QCOMPARE(w2.session().settings().comfort_clearance_m, 2.75);
        QCOMPARE(w2.vehicleDock().findChild<QDoubleSpinBox*>("comfortClearance")->value(), 2.75);
        QCOMPARE(w2.vehicleDock().settings().comfort_clearance_m, 2.75);

        // A negative value in the settings file is refused (defaults), like the CLI refuses it.
        gui::PlannerSettings bad;
        bad.comfort_clearance_m = -1.0;
        QVERIFY(!bad.validate().isEmpty());
        QSettings().clear();
    }

    void comfortDetourIsAPercentageThatReachesThePlanner() {
        gui::VehicleDock dock;
        auto* detour = dock.findChild<QDoubleSpinBox*>("comfortDetour");
        QVERIFY(detour);
        QCOMPARE(detour->suffix(), QStringLiteral(" %"));
        QCOMPARE(dock.settings().toParams().comfort_detour, planner::PlannerParams{}.comfort_detour);  // default
        detour->setValue(4.0);
        QCOMPARE(dock.settings().comfort_detour_pct, 4.0);
        QCOMPARE(dock.settings().toParams().comfort_detour, 0.04);
        gui::PlannerSettings bad;
        bad.comfort_detour_pct = -1.0;
        QVERIFY(!bad.validate().isEmpty());
    }

    void timeLimitGoesDownToAMillisecond() {
        gui::VehicleDock dock;
        auto* limit = dock.findChild<QDoubleSpinBox*>("timeLimit");
        QVERIFY(limit);
        QVERIFY(limit->minimum() <= 0.001);
        QCOMPARE(limit->suffix(), QStringLiteral(" s"));
        limit->setValue(0.001);
        QCOMPARE(dock.settings().time_limit_s, 0.001);
        QVERIFY(dock.settings().validate().isEmpty());
        limit->setValue(10.0);
        QCOMPARE(dock.settings().time_limit_s, 10.0);
    }
};

QTEST_MAIN(TestSettings)
#include "test_settings.moc"
