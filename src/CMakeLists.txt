add_subdirectory(engine)
add_subdirectory(model)
add_subdirectory(io)
add_subdirectory(app)
