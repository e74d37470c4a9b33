#pragma once
// Autosave: crash-safe editing. The document's unsaved state — projectJson(): map files,
// profile, objective, user areas, start/goal — is written atomically (QSaveFile) to a recovery
// file at most kMaxDelayMs after the first unsaved edit, and removed on a clean exit (the
// destructor) or when the state equals the project just saved or opened. A recovery file found
// at construction is a run that did not exit cleanly: it is held (neither overwritten nor
// removed) until the window restores, discards or moves it aside.

#include <memory>
#include <optional>

#include <QElapsedTimer>
#include <QJsonObject>
#include <QObject>
#include <QString>
#include <QTimer>

class QLockFile;

namespace offroad::gui {

class Session;

class Autosave : public QObject {
    Q_OBJECT
  public:
    static constexpr int kDebounceMs = 1000;  ///< quiet time after an edit before writing
    static constexpr int kMaxDelayMs = 4000;  ///< latest write after the first unsaved edit
    /// $OFFROAD_RECOVERY_DIR/recovery.offroad, else <AppDataLocation>/recovery.offroad.
    static QString recoveryPath();

    explicit Autosave(Session& session, QObject* parent = nullptr);
    ~Autosave() override;  ///< a clean exit: removes the recovery file this instance wrote

    QString path() const { return path_; }
    /// False when another running instance holds the recovery file's lock (path + ".lock"):
    /// this one then neither writes nor recovers.
    bool active() const { return active_; }
    /// A previous run's recovery file, held since construction and not yet resolved.
    bool hasRecovery() const { return active_ && held_; }
    /// The held file becomes this instance's own (restored: it is rewritten with the state).
    void adoptRecovery();
    /// The restore failed (its map did not load): the file is held again, kept for the next
    /// start.
    void holdRecovery();
    /// The user declined the held file: removed.
    void discardRecovery();
    /// A held file that cannot be read: renamed to path + ".corrupt-<UTC time>"; the new path
    /// (empty when the rename failed, the file is then left where it is and still held).
    QString moveRecoveryAside();

    /// The state of the document as last saved or opened (nullopt: never saved, so any state
    /// is unsaved). While the session's state equals it nothing is written and the file is
    /// removed; called by the window after a save, an open, and a restore (nullopt).
    void setBaseline(std::optional<QJsonObject> saved);
    /// The session has a map and its state differs from the baseline.
    bool modified() const;
    /// Writes (or removes) now instead of when the timer fires; false when the write failed.
    bool flush();

  signals:
    void written(const QString& path);
    /// The recovery file could not be written (one line; sent once until a write succeeds).
    void writeFailed(const QString& message);

  private:
    void edited();

    Session& session_;
    QString path_;
    std::unique_ptr<QLockFile> lock_;
    bool active_ = false;
    bool held_ = false;
    bool pending_ = false;
    bool failing_ = false;
    QTimer timer_;
    QElapsedTimer first_edit_;
    std::optional<QJsonObject> baseline_;
};

}  // namespace offroad::gui
