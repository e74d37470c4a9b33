#pragma once
// BackgroundJobs: a thread pool whose jobs run off the GUI thread and whose results come back
// to the GUI thread, both handed over through queues of its own under a std::mutex.

#include <deque>
#include <functional>
#include <mutex>

#include <QObject>
#include <QPointer>
#include <QThreadPool>

namespace offroad::mapview {

class BackgroundJobs : public QObject {
    Q_OBJECT
  public:
    /// Results are delivered only while receiver (on the GUI thread) still exists. keep_threads:
    /// the pool's threads never expire (per-thread PROJ/GDAL contexts stay warm).
    BackgroundJobs(QObject* receiver, int threads, bool keep_threads = false);
    ~BackgroundJobs() override;  ///< drops the queued jobs, waits for the running ones
    BackgroundJobs(const BackgroundJobs&) = delete;
    BackgroundJobs& operator=(const BackgroundJobs&) = delete;

    /// Runs work on a pool thread (jobs start in the order given), then done on the GUI thread.
    /// Call from the GUI thread.
    void run(std::function<void()> work, std::function<void()> done);
    /// Runs fn on the GUI thread soon (after the calls queued before it). Call from a job.
    void post(std::function<void()> fn);
    /// Drops the jobs not yet started (their done calls never come). Call from the GUI thread.
    void clear();
    /// Drops the jobs not yet started and waits for the running ones (their done calls still
    /// arrive through the event loop).
    void clearAndWait();

  private:
    struct Job {
        std::function<void()> work;
        std::function<void()> done;
    };
    void runNext();              ///< pool thread: the oldest job, then queues its done call
    Q_INVOKABLE void deliver();  ///< GUI thread: the queued calls, oldest first

    // Jobs and their results pass through these queues under mutex_ (rather than only through
    // QThreadPool's and the event loop's own queues): the hand-over between the threads is then
    // visible to ThreadSanitizer, which does not see Qt's futex-based locks.
    QPointer<QObject> receiver_;
    std::mutex mutex_;
    std::deque<Job> jobs_;
    std::deque<std::function<void()>> deliveries_;
    QThreadPool pool_;
};

}  // namespace offroad::mapview
