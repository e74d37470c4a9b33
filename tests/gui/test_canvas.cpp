// Qt Test of the map canvas (widgets/map): opening rasters, georeference, rendering.

#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QTemporaryDir>
#include <QtTest>

#include "map/map_canvas.hpp"

using offroad::mapview::MapCanvas;

class TestCanvas : public QObject {
    Q_OBJECT
private slots:
    void opensDemoMap();
};

void TestCanvas::opensDemoMap() {
    const QString path = QStringLiteral(OFFROAD_DEMO_DIR) + "/base.tif";
    if (!QFileInfo::exists(path)) QSKIP(qPrintable("demo map not built: " + path));
    MapCanvas canvas;
    canvas.resize(800, 600);
    canvas.show();
    QString error;
    QVERIFY2(canvas.openRaster(path, &error), qPrintable(error));
    QVERIFY(canvas.hasRaster());
    QVERIFY(canvas.rasterSize().width() > 0);
}

QTEST_MAIN(TestCanvas)
#include "test_canvas.moc"
