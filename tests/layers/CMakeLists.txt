# No include points up a layer (docs/architecture.md, "Layers").
add_test(NAME windbob_layers COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_layers.sh)
