# dlm/ is four libraries, lowest first: text (reading words) and model (the
# network) are what planning/ may use; synthetic (invented people and their
# driving) and training (trainer, evaluation) are for data and experiments.
# None of them knows a map: they use geometry/ and core/ only.
add_subdirectory(text)
add_subdirectory(synthetic)
add_subdirectory(model)
add_subdirectory(training)
