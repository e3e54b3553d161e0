// std::visit over lambdas, one per alternative: Overloaded{[](double*) {...}, [](int*) {...}}
// (private to the scene layer: the readers and the declaration of the scene's fields).
#pragma once

namespace feedsim {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
// The deduction guide C++17 needs (clang 14 does not deduce an aggregate's arguments by itself).
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace feedsim
