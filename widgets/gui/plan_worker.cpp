#include "gui/plan_worker.hpp"

#include <utility>

#include <QMetaObject>

namespace offroad::gui {

PlanWorker::PlanWorker() {
    pool_.setMaxThreadCount(1);
    pool_.setExpiryTimeout(-1);  // keep the thread: PROJ/GDAL per-thread contexts stay warm
}

PlanWorker::~PlanWorker() {
    pool_.waitForDone();
}

void PlanWorker::run(QObject* receiver, std::function<void()> work, std::function<void()> done) {
    {
        const std::lock_guard lock(mutex_);
        jobs_.push_back(Job{receiver, std::move(work), std::move(done)});
    }
    // One thread: the pool runs these in order, so each takes the oldest job.
    pool_.start([this] { runNext(); });
}

void PlanWorker::runNext() {
    Job job;
    {
        const std::lock_guard lock(mutex_);
        job = std::move(jobs_.front());
        jobs_.pop_front();
    }
    job.work();
    {
        const std::lock_guard lock(mutex_);
        deliveries_.push_back(Delivery{std::move(job.receiver), std::move(job.done)});
    }
    QMetaObject::invokeMethod(this, "deliver", Qt::QueuedConnection);
}

void PlanWorker::post(QObject* receiver, std::function<void()> fn) {
    {
        const std::lock_guard lock(mutex_);
        deliveries_.push_back(Delivery{receiver, std::move(fn)});
    }
    QMetaObject::invokeMethod(this, "deliver", Qt::QueuedConnection);
}

void PlanWorker::deliver() {
    // One at a time, oldest first: a call that processes events (and so a nested deliver) does
    // not overtake the ones queued before it.
    for (;;) {
        Delivery call;
        {
            const std::lock_guard lock(mutex_);
            if (deliveries_.empty()) return;
            call = std::move(deliveries_.front());
            deliveries_.pop_front();
        }
        if (call.receiver) call.fn();
    }
}

void PlanWorker::wait() {
    pool_.waitForDone();
}

}  // namespace offroad::gui
