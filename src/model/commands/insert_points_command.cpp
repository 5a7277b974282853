#include "model/commands/insert_points_command.h"

namespace curves::model {

InsertPointsCommand::InsertPointsCommand(Document& document, CurveId curve, std::vector<PointRun> runs,
                                         const QString& text, QUndoCommand* parent)
    : QUndoCommand(text, parent), m_document(document), m_curve(curve), m_runs(std::move(runs))
{
}

void InsertPointsCommand::redo()
{
    m_document.insertPoints(m_curve, m_runs);
}

void InsertPointsCommand::undo()
{
    m_document.removePoints(m_curve, m_runs);
}

}  // namespace curves::model
