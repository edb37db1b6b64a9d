// --png FILE: the SVG text a figure writer produced, rendered in-process
// with librsvg onto a cairo image (so no rsvg-convert need be installed).
#include <cairo.h>
#include <librsvg/rsvg.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "png.hpp"

namespace dexcube::scenarios::figures {

namespace {

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

std::runtime_error failure(const std::string& what, GError* error) {
  const std::string why = error != nullptr ? error->message : "unknown error";
  if (error != nullptr) g_error_free(error);
  return std::runtime_error("--png: " + what + ": " + why);
}

}  // namespace

std::string svg_to_png(const std::string& svg) {
  GError* error = nullptr;
  std::unique_ptr<RsvgHandle, void (*)(gpointer)> handle(
      rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg.data()), svg.size(), &error), g_object_unref);
  if (!handle) throw failure("librsvg could not read the figure", error);
  gdouble w = 0, h = 0;
  if (!rsvg_handle_get_intrinsic_size_in_pixels(handle.get(), &w, &h) || !(w >= 1 && h >= 1) || w > 20000 ||
      h > 20000) {
    throw std::runtime_error("--png: the figure has no usable width and height in pixels");
  }
  const int width = static_cast<int>(std::ceil(w)), height = static_cast<int>(std::ceil(h));
  std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t*)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height), cairo_surface_destroy);
  std::unique_ptr<cairo_t, void (*)(cairo_t*)> cr(cairo_create(surface.get()), cairo_destroy);
  // A white page, as a browser shows the SVG.
  cairo_set_source_rgb(cr.get(), 1, 1, 1);
  cairo_paint(cr.get());
  const RsvgRectangle viewport{0, 0, static_cast<double>(width), static_cast<double>(height)};
  if (!rsvg_handle_render_document(handle.get(), cr.get(), &viewport, &error)) {
    throw failure("librsvg could not draw the figure", error);
  }
  cairo_surface_flush(surface.get());
  std::string out;
  if (cairo_surface_write_to_png_stream(surface.get(), append, &out) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("--png: cairo could not encode the image");
  }
  return out;
}

}  // namespace dexcube::scenarios::figures
