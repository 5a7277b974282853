#pragma once
// RAII bracket around QUndoStack::beginMacro/endMacro: a grouped edit is one undo entry, and an
// early return cannot leave the macro open.

#include <QUndoStack>

namespace curves::model {

class MacroGuard {
public:
    MacroGuard(QUndoStack& stack, const QString& text) : m_stack(stack) { m_stack.beginMacro(text); }
    ~MacroGuard() { m_stack.endMacro(); }
    MacroGuard(const MacroGuard&) = delete;
    MacroGuard& operator=(const MacroGuard&) = delete;

private:
    QUndoStack& m_stack;
};

}  // namespace curves::model
