#include "magDEM/parallel/InProcessCommunicator.hpp"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace magDEM {

struct InProcessCommunicator::Shared {
    explicit Shared(int n) : processors(n), mailbox(n * n), slots(n) {}
    int processors;
    std::mutex mutex;
    std::condition_variable changed;
    std::vector<std::deque<std::vector<double>>> mailbox; // [from * n + to]
    std::vector<std::vector<double>> slots, result;       // of the collective in progress
    int arrived = 0;
    long generation = 0;
    bool aborted = false;

    void throwIfAborted() const
    {
        if (aborted) throw std::runtime_error("magDEM: another processor stopped with an error");
    }
};

int InProcessCommunicator::size() const { return shared_->processors; }

std::vector<double> InProcessCommunicator::sendReceive(int to, const std::vector<double>& data, int from)
{
    Shared& s = *shared_;
    std::unique_lock<std::mutex> lock(s.mutex);
    if (to >= 0) {
        s.mailbox[rank_ * s.processors + to].push_back(data);
        s.changed.notify_all();
    }
    if (from < 0) return {};
    auto& box = s.mailbox[from * s.processors + rank_];
    s.changed.wait(lock, [&] { return !box.empty() || s.aborted; });
    if (box.empty()) s.throwIfAborted(); // a message already sent is still delivered
    std::vector<double> received = std::move(box.front());
    box.pop_front();
    return received;
}

std::vector<std::vector<double>> InProcessCommunicator::allGather(const std::vector<double>& data)
{
    Shared& s = *shared_;
    std::unique_lock<std::mutex> lock(s.mutex);
    s.slots[rank_] = data;
    const long generation = s.generation;
    if (++s.arrived == s.processors) {
        s.result = s.slots;
        s.arrived = 0;
        ++s.generation;
        s.changed.notify_all();
    } else {
        s.changed.wait(lock, [&] { return s.generation != generation || s.aborted; });
        if (s.generation == generation) s.throwIfAborted();
    }
    return s.result; // kept until every processor has taken it: the next needs them all
}

double InProcessCommunicator::sum(double value)
{
    double total = 0.0;
    for (const auto& v : allGather({value})) total += v.front();
    return total;
}

double InProcessCommunicator::max(double value)
{
    const auto all = allGather({value});
    double m = all.front().front();
    for (const auto& v : all) m = std::max(m, v.front());
    return m;
}

double InProcessCommunicator::min(double value)
{
    const auto all = allGather({value});
    double m = all.front().front();
    for (const auto& v : all) m = std::min(m, v.front());
    return m;
}

std::int64_t InProcessCommunicator::sum(std::int64_t value)
{
    std::int64_t total = 0;
    for (const auto& v : allGather({static_cast<double>(value)})) total += static_cast<std::int64_t>(v.front());
    return total;
}

std::vector<std::vector<double>> InProcessCommunicator::gather(const std::vector<double>& data)
{
    auto all = allGather(data);
    return rank_ == 0 ? all : std::vector<std::vector<double>>{};
}

void InProcessCommunicator::run(int processors, const std::function<void(std::shared_ptr<Communicator>)>& body)
{
    if (processors < 1) throw std::invalid_argument("magDEM: at least one processor, not " + std::to_string(processors));
    auto shared = std::make_shared<Shared>(processors);
    std::vector<std::exception_ptr> errors(processors);
    std::vector<std::thread> threads;
    for (int r = 0; r < processors; ++r)
        threads.emplace_back([&, r] {
            try {
                body(std::make_shared<InProcessCommunicator>(shared, r));
            } catch (...) {
                errors[r] = std::current_exception();
                std::lock_guard<std::mutex> lock(shared->mutex);
                shared->aborted = true;
                shared->changed.notify_all();
            }
        });
    for (auto& t : threads) t.join();
    // The first error by rank that is not the echo of another's.
    for (const auto& e : errors) {
        if (!e) continue;
        try {
            std::rethrow_exception(e);
        } catch (const std::runtime_error& echo) {
            if (std::string(echo.what()) == "magDEM: another processor stopped with an error") continue;
            throw;
        }
    }
    for (const auto& e : errors)
        if (e) std::rethrow_exception(e);
}

} // namespace magDEM
