#include "vibwalk/render/image.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "vibwalk/io/part_file.hpp"

namespace vibwalk::render {

bool write_png(const std::string& path, const Image& image, std::string* error) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != std::size_t(image.width) * image.height * 4) {
    if (error) *error = path + ": image has no pixels or a wrong buffer size";
    return false;
  }
  // Encoded in memory, then written through io::PartFile: every write, the flush and the
  // close are checked (stb's own file writer does not check them), never through a symlink.
  std::string png;
  auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                               static_cast<std::size_t>(size));
  };
  if (!stbi_write_png_to_func(append, &png, image.width, image.height, 4, image.rgba.data(),
                              image.width * 4)) {
    if (error) *error = path + ": cannot encode PNG";
    return false;
  }
  return io::write_file_safely(path, png, error);
}

std::optional<Image> read_png(const std::string& path, std::string* error) {
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  if (data == nullptr) {
    if (error) *error = path + ": cannot read image: " + stbi_failure_reason();
    return std::nullopt;
  }
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.assign(data, data + std::size_t(w) * h * 4);
  stbi_image_free(data);
  return img;
}

}  // namespace vibwalk::render
