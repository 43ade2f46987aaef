-- Hostile: never ends, and catches the error that stops it.
while true do
  pcall(function() while true do end end)
end
