// SPDX-License-Identifier: MIT
// What an event runs: a move-only void() callable that keeps callables up to kInline bytes inside
// itself. std::function stores only trivially copyable captures of ≤ 16 bytes in place, so every
// arrival event (a receiver pointer and a shared_ptr) and every frame handed to software (the event
// and a copy of the frame) cost a heap allocation and a free; the simulator schedules hundreds of
// thousands of events per simulated minute. Larger callables still go to the heap.
#pragma once

#include <cstddef>
#include <new>
#include <type_traits>
#include <utility>

namespace landloc::sim {

class EventAction {
 public:
  static constexpr std::size_t kInline = 192;  // SimRadio::deliver's event and frame copy fit

  EventAction() = default;
  EventAction(std::nullptr_t) {}  // NOLINT: like std::function, an empty action from nullptr
  template <class F, class D = std::decay_t<F>, class = std::enable_if_t<!std::is_same_v<D, EventAction>>>
  EventAction(F&& f) {  // NOLINT: implicit, so lambdas pass where an action is expected
    emplace(std::forward<F>(f));
  }
  // Builds the callable in place (after destroying what was held): EventQueue puts an event's
  // captures straight into its slot this way, without a temporary action moved in.
  template <class F, class D = std::decay_t<F>, class = std::enable_if_t<!std::is_same_v<D, EventAction>>>
  void emplace(F&& f) {
    reset();
    if constexpr (sizeof(D) <= kInline && alignof(D) <= alignof(std::max_align_t) && std::is_nothrow_move_constructible_v<D>) {
      ::new (static_cast<void*>(storage_)) D(std::forward<F>(f));
      ops_ = &kInlineOps<D>;
    } else {
      *reinterpret_cast<D**>(storage_) = new D(std::forward<F>(f));
      ops_ = &kHeapOps<D>;
    }
  }
  EventAction(EventAction&& o) noexcept : ops_(o.ops_) {
    if (ops_) ops_->move(o.storage_, storage_);
    o.ops_ = nullptr;
  }
  EventAction& operator=(EventAction&& o) noexcept {
    if (this != &o) {
      reset();
      ops_ = o.ops_;
      if (ops_) ops_->move(o.storage_, storage_);
      o.ops_ = nullptr;
    }
    return *this;
  }
  EventAction(const EventAction&) = delete;
  EventAction& operator=(const EventAction&) = delete;
  ~EventAction() { reset(); }

  explicit operator bool() const { return ops_ != nullptr; }
  void operator()() { ops_->call(storage_); }
  void reset() {
    if (ops_) ops_->destroy(storage_);
    ops_ = nullptr;
  }

 private:
  struct Ops {
    void (*call)(void*);
    void (*move)(void* from, void* to);  // move-constructs into `to` and destroys `from`
    void (*destroy)(void*);
  };
  template <class D>
  static constexpr Ops kInlineOps = {
      [](void* p) { (*static_cast<D*>(p))(); },
      [](void* from, void* to) {
        ::new (to) D(std::move(*static_cast<D*>(from)));
        static_cast<D*>(from)->~D();
      },
      [](void* p) { static_cast<D*>(p)->~D(); }};
  template <class D>
  static constexpr Ops kHeapOps = {
      [](void* p) { (**static_cast<D**>(p))(); },
      [](void* from, void* to) { *static_cast<D**>(to) = *static_cast<D**>(from); },
      [](void* p) { delete *static_cast<D**>(p); }};

  alignas(std::max_align_t) unsigned char storage_[kInline];
  const Ops* ops_ = nullptr;
};

}  // namespace landloc::sim
