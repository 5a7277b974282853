#pragma once
// QUndoCommand::id() values: commands with the same id may merge (within one gesture only).

namespace curves::model {

enum CommandId : int {
    MovePointsId = 1,
    MoveTangentsId,
    SetPropertiesId,
    SetStyleId,
};

}  // namespace curves::model
