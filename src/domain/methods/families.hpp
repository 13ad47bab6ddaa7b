#pragma once
/// The method families of the kitting domain, one source file each (docs/domain.md's task tree):
/// register_methods (methods.cpp) calls them in this order. Within a task, the order in which
/// methods are added is RAE's order of preference: keep it.
#include "raekit/acting/method.hpp"
#include "raekit/domain/methods.hpp"

namespace raekit::domain::methods {

/// fulfil_order: m_fulfil (order.cpp).
void register_order(acting::MethodLibrary& lib, const MethodOptions& o);
/// build_kit: m_on_agv; deliver_kit: m_deliver (kit.cpp).
void register_kit(acting::MethodLibrary& lib, const MethodOptions& o);
/// fill_slot: m_out_of_reach, m_fill, m_fill_again, m_fill_wait, m_give_up (slot.cpp).
void register_slot(acting::MethodLibrary& lib, const MethodOptions& o);
/// transfer: m_direct, m_relay, m_flip (transfer.cpp).
void register_transfer(acting::MethodLibrary& lib, const MethodOptions& o);
/// hand_over: m_hand_over (flip.cpp).
void register_flip(acting::MethodLibrary& lib, const MethodOptions& o);
/// get_part: m_await_belt, m_from_bin, m_from_belt, m_from_tray; pick_from: m_pick_bin,
/// m_pick_belt (pick.cpp).
void register_pick(acting::MethodLibrary& lib, const MethodOptions& o);
/// place_part: m_place, m_place_again, m_recover; recover_part: m_repick_dropped,
/// m_fetch_another (place.cpp).
void register_place(acting::MethodLibrary& lib, const MethodOptions& o);
/// check_part: m_qc_sense, m_qc_deferred (qc.cpp).
void register_qc(acting::MethodLibrary& lib, const MethodOptions& o);
/// discard: m_put_back, m_throw_away, m_leave_on_tray; let_go: m_let_go (discard.cpp).
void register_discard(acting::MethodLibrary& lib, const MethodOptions& o);
/// clear_hands: m_release_here, m_clear, m_back_out (hands.cpp).
void register_hands(acting::MethodLibrary& lib, const MethodOptions& o);
/// stock_part: m_stock (stock.cpp).
void register_stock(acting::MethodLibrary& lib, const MethodOptions& o);

}  // namespace raekit::domain::methods
