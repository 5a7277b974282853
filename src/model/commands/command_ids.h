#pragma once
// QUndoCommand::id() values: commands with the same id may merge (within one gesture only).

namespace curves::model {

enum CommandId : int {
    SetPropertiesId = 1,
};

}  // namespace curves::model
