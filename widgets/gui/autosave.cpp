#include "gui/autosave.hpp"

#include <algorithm>

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLockFile>
#include <QStandardPaths>

#include "gui/project_file.hpp"
#include "gui/session.hpp"

namespace offroad::gui {

QString Autosave::recoveryPath() {
    QString dir = qEnvironmentVariable("OFFROAD_RECOVERY_DIR");
    if (dir.isEmpty()) dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    return QDir(dir).absoluteFilePath("recovery.offroad");
}

Autosave::Autosave(Session& session, QObject* parent)
    : QObject(parent), session_(session), path_(recoveryPath()) {
    QDir().mkpath(QFileInfo(path_).absolutePath());
    lock_ = std::make_unique<QLockFile>(path_ + ".lock");
    lock_->setStaleLockTime(0);  // stale only when its process is gone (a crash, a kill)
    active_ = lock_->tryLock(0);
    held_ = active_ && QFileInfo::exists(path_);
    timer_.setSingleShot(true);
    connect(&timer_, &QTimer::timeout, this, [this] { flush(); });
    for (auto signal : {&Session::areasChanged, &Session::posesChanged, &Session::settingsChanged,
                        &Session::mapLoaded, &Session::terrainChanged})
        connect(&session_, signal, this, &Autosave::edited);
}

Autosave::~Autosave() {
    if (active_ && !held_) QFile::remove(path_);
}

void Autosave::adoptRecovery() {
    held_ = false;
}

void Autosave::holdRecovery() {
    held_ = active_ && QFileInfo::exists(path_);
}

void Autosave::discardRecovery() {
    if (!held_) return;
    QFile::remove(path_);
    held_ = false;
}

QString Autosave::moveRecoveryAside() {
    const QString aside =
        path_ + ".corrupt-" + QDateTime::currentDateTimeUtc().toString("yyyyMMdd-HHmmss");
    if (!QFile::rename(path_, aside)) return {};
    held_ = false;
    return aside;
}

void Autosave::setBaseline(std::optional<QJsonObject> saved) {
    baseline_ = std::move(saved);
    if (!active_ || held_) return;
    if (!modified()) {
        timer_.stop();
        pending_ = false;
        QFile::remove(path_);
        return;
    }
    edited();
}

bool Autosave::modified() const {
    const auto state = projectJson(session_);
    return state && (!baseline_ || *state != *baseline_);
}

void Autosave::edited() {
    if (!active_ || held_) return;
    if (!pending_) {
        pending_ = true;
        first_edit_.start();
    }
    // Restarted by every edit, but never later than kMaxDelayMs after the first one.
    const qint64 left = kMaxDelayMs - first_edit_.elapsed();
    timer_.start(int(std::clamp<qint64>(left, 0, kDebounceMs)));
}

bool Autosave::flush() {
    if (!active_ || held_) return false;
    if (session_.loading()) {  // the state is half old, half new: again once loaded
        timer_.start(250);
        return true;
    }
    timer_.stop();
    pending_ = false;
    const auto state = projectJson(session_);
    if (!state) return true;  // no map: nothing to recover
    if (baseline_ && *state == *baseline_) {
        QFile::remove(path_);
        return true;
    }
    QJsonObject o = *state;
    o["autosaved_utc"] = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
    if (!writeProject(o, path_)) {
        if (!failing_) emit writeFailed(tr("%1: the recovery file cannot be written").arg(path_));
        failing_ = true;
        return false;
    }
    failing_ = false;
    emit written(path_);
    return true;
}

}  // namespace offroad::gui
