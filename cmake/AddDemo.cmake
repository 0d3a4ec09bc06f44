# add_demo(NAME DIR): one demo = demos/DIR/NAME.cpp + shaders/DIR/.
function(add_demo name dir)
endfunction()
