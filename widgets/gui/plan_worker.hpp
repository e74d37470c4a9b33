#pragma once
// PlanWorker: the one worker thread on which the Session runs map loading, MapBuilder edits and
// plans, one job at a time, reporting back to the GUI thread through a queue of its own.

#include <deque>
#include <functional>
#include <mutex>

#include <QObject>
#include <QPointer>
#include <QThreadPool>

namespace offroad::gui {

class PlanWorker : public QObject {
    Q_OBJECT
  public:
    PlanWorker();
    ~PlanWorker() override;  ///< waits for the running job
    PlanWorker(const PlanWorker&) = delete;
    PlanWorker& operator=(const PlanWorker&) = delete;

    /// Runs work on the worker thread, then done on the GUI thread (dropped if the receiver is
    /// gone by then). Call from the GUI thread.
    void run(QObject* receiver, std::function<void()> work, std::function<void()> done);
    /// Runs fn on the GUI thread soon, unless the receiver is gone by then. Call from the worker.
    void post(QObject* receiver, std::function<void()> fn);
    /// Waits for the running job (its done call still arrives through the event loop).
    void wait();

  private:
    struct Job {
        QPointer<QObject> receiver;
        std::function<void()> work;
        std::function<void()> done;
    };
    struct Delivery {
        QPointer<QObject> receiver;
        std::function<void()> fn;
    };
    void runNext();              ///< worker: the oldest job, then queues its done call
    Q_INVOKABLE void deliver();  ///< GUI thread: the queued calls, oldest first

    // Jobs and their results pass through these queues under mutex_ (rather than only through
    // Qt's own queues): the hand-over between the threads is then visible to ThreadSanitizer,
    // which does not see Qt's futex-based locks.
    std::mutex mutex_;
    std::deque<Job> jobs_;
    std::deque<Delivery> deliveries_;
    QThreadPool pool_;
};

}  // namespace offroad::gui
