#pragma once
// PlanWorker: the one worker thread on which the Session runs map loading, MapBuilder edits and
// plans, one job at a time, reporting back to the GUI thread through queued calls.

#include <functional>

#include <QObject>
#include <QPointer>
#include <QThreadPool>

namespace offroad::gui {

class PlanWorker {
public:
    PlanWorker();
    ~PlanWorker();  ///< waits for the running job
    PlanWorker(const PlanWorker&) = delete;
    PlanWorker& operator=(const PlanWorker&) = delete;

    /// Runs work on the worker thread, then done on receiver's thread (dropped if the receiver
    /// is gone by then).
    void run(QObject* receiver, std::function<void()> work, std::function<void()> done);
    /// Waits for the running job (its done call still arrives through the event loop).
    void wait();

private:
    QThreadPool pool_;
};

}  // namespace offroad::gui
